#include "orbitank/control/joint_position_controller.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

namespace {
// |q_d - q_hat| [rad] within which a stuck motor's integral is frozen (8 um at 0.8 m reach).
constexpr double kHoldBand = 1e-5;
}  // namespace

JointPositionController::JointPositionController(int n, ConstRefVectorX effort_limit,
                                                 ConstRefVectorX K_inv, ConstRefVectorX k_T,
                                                 const JointPositionControllerParams& params)
    : params_(params) {
  params.Validate(ParamPath("joint position controller"), {n});
  ORBITANK_THROW_UNLESS(effort_limit.size() == n && K_inv.size() == n && k_T.size() == n,
                        "joint position controller: effort limits, K^-1 and K_T need ", n,
                        " values");
  limit_ =
      params.integral_limit.size() ? VectorX(params.integral_limit) : VectorX(0.2 * effort_limit);
  K_inv_ = K_inv;
  // K_D / (1 + K_T): the steady motor velocity the K_D term takes away from tau_d.
  kd_ff_ = params.k_D.cwiseQuotient(VectorX::Ones(n) + k_T);
  K_P_ = params.K_P.size() ? params.K_P : VectorX::Zero(n);
  K_I_ = params.K_I.size() ? params.K_I : VectorX::Zero(n);
  D_P_ = params.D_P.size() ? params.D_P : VectorX::Zero(n);
  integral_.setZero(n);
}

bool JointPositionController::DesignJoint(int j, const TwoMassJoint& joint) {
  if (params_.K_P.size() && params_.K_I.size() && params_.D_P.size()) return true;
  const StateFeedbackDesign d = DesignStateFeedback(joint, params_.omega_p(), params_.zeta_p);
  if (!d.ok) {
    reason_ = "joint " + std::to_string(j + 1) + ": " + d.reason;
    return false;
  }
  if (!params_.K_P.size()) K_P_[j] = d.k_p;
  if (!params_.D_P.size()) D_P_[j] = d.k_d;
  if (!params_.K_I.size()) K_I_[j] = d.k_i;
  return true;
}

void JointPositionController::Reset() { integral_.setZero(); }

double JointPositionController::Proportional(int j, double q_d, double dq_d, double theta,
                                             double dtheta, double tau_ff) const {
  const double theta_d = q_d + K_inv_[j] * tau_ff;  // motor angle that gives q_d under tau_ff
  return K_P_[j] * (theta_d - theta) + D_P_[j] * (dq_d - dtheta) + tau_ff + kd_ff_[j] * dq_d;
}

void JointPositionController::Preload(ConstRefVectorX tau_now, ConstRefVectorX q_d,
                                      ConstRefVectorX dq_d, ConstRefVectorX theta,
                                      ConstRefVectorX dtheta, ConstRefVectorX tau_ff) {
  for (int j = 0; j < K_P_.size(); ++j) {
    const double pd = Proportional(j, q_d[j], dq_d[j], theta[j], dtheta[j], tau_ff[j]);
    const double i_term = std::clamp(tau_now[j] - pd, -limit_[j], limit_[j]);
    integral_[j] = K_I_[j] > 0.0 ? i_term / K_I_[j] : 0.0;
  }
}

void JointPositionController::Compute(
    ConstRefVectorX q_d, ConstRefVectorX dq_d, ConstRefVectorX tau_ff, ConstRefVectorX q_hat,
    ConstRefVectorX theta, ConstRefVectorX dtheta, double dt,
    const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& saturated,
    const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& hold, RefVectorX tau_d) {
  for (int j = 0; j < K_P_.size(); ++j) {
    const double e = q_d[j] - q_hat[j];
    // Anti-windup: conditional integration (no integration that deepens a saturation) + clamp.
    const bool sat = saturated.size() > j && saturated[j];
    const double i_now = K_I_[j] * integral_[j];
    // Frozen only near the goal: a larger error keeps integrating until the motor breaks away.
    const bool held = hold.size() > j && hold[j] && std::abs(e) < kHoldBand;
    if (!(sat && e * i_now > 0.0) && !held && K_I_[j] > 0.0) {
      const double lim = limit_[j] / K_I_[j];
      integral_[j] = std::clamp(integral_[j] + e * dt, -lim, lim);
    }
    tau_d[j] =
        Proportional(j, q_d[j], dq_d[j], theta[j], dtheta[j], tau_ff[j]) + K_I_[j] * integral_[j];
  }
}

void JointPositionController::MotorDamping(ConstRefVectorX dtheta, RefVectorX u_add) const {
  u_add = -params_.k_D.cwiseProduct(dtheta);  // -K_D theta_dot (interpretation.md#table-1)
}

}  // namespace orbitank
