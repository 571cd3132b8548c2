#include "orbitank/control/joint_position_controller.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

JointPositionController::JointPositionController(int n, ConstRefVectorX effort_limit,
                                                 const JointPositionControllerParams& params)
    : params_(params) {
  params.Validate(ParamPath("joint position controller"), {n});
  ORBITANK_THROW_UNLESS(effort_limit.size() == n, "joint position controller: effort limits size");
  limit_ =
      params.integral_limit.size() ? VectorX(params.integral_limit) : VectorX(0.2 * effort_limit);
  K_P_.setZero(n);
  K_I_.setZero(n);
  D_P_.setZero(n);
  integral_.setZero(n);
  Design(VectorX::Ones(n));
}

void JointPositionController::Design(ConstRefVectorX m) {
  const double w = params_.omega_p();
  for (int j = 0; j < K_P_.size(); ++j) {
    const double mj = (std::isfinite(m[j]) && m[j] > 0.0) ? m[j] : 1.0;
    K_P_[j] = params_.K_P.size() ? params_.K_P[j] : mj * w * w;
    D_P_[j] = params_.D_P.size() ? params_.D_P[j] : 2.0 * params_.zeta_p * mj * w;
    K_I_[j] = params_.K_I.size() ? params_.K_I[j] : K_P_[j] * params_.omega_i;
  }
}

void JointPositionController::Reset() { integral_.setZero(); }

void JointPositionController::Preload(ConstRefVectorX tau_now, ConstRefVectorX q_d,
                                      ConstRefVectorX dq_d, ConstRefVectorX q_hat,
                                      ConstRefVectorX dq_hat, ConstRefVectorX tau_ff) {
  for (int j = 0; j < K_P_.size(); ++j) {
    const double pd = K_P_[j] * (q_d[j] - q_hat[j]) + D_P_[j] * (dq_d[j] - dq_hat[j]) + tau_ff[j];
    double i_term = tau_now[j] - pd;  // K_I * integral must supply the rest
    i_term = std::max(-limit_[j], std::min(limit_[j], i_term));
    integral_[j] = K_I_[j] > 0.0 ? i_term / K_I_[j] : 0.0;
  }
}

void JointPositionController::Compute(
    ConstRefVectorX q_d, ConstRefVectorX dq_d, ConstRefVectorX tau_ff, ConstRefVectorX q_hat,
    ConstRefVectorX dq_hat, double dt,
    const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& saturated, RefVectorX tau_d) {
  for (int j = 0; j < K_P_.size(); ++j) {
    const double e = q_d[j] - q_hat[j];
    // Anti-windup: conditional integration (no integration that deepens a saturation) + clamp.
    const bool sat = saturated.size() > j && saturated[j];
    const double i_now = K_I_[j] * integral_[j];
    if (!(sat && e * i_now > 0.0) && K_I_[j] > 0.0) {
      integral_[j] += e * dt;
      const double lim = limit_[j] / K_I_[j];
      integral_[j] = std::max(-lim, std::min(lim, integral_[j]));
    }
    tau_d[j] = K_P_[j] * e + K_I_[j] * integral_[j] + D_P_[j] * (dq_d[j] - dq_hat[j]) + tau_ff[j];
  }
}

void JointPositionController::MotorDamping(ConstRefVectorX dtheta, RefVectorX u_add) const {
  u_add = -params_.k_D.cwiseProduct(dtheta);  // -K_D theta_dot (interpretation.md#table-1)
}

}  // namespace orbitank
