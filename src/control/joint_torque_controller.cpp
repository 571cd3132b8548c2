#include "orbitank/control/joint_torque_controller.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

JointTorqueController::JointTorqueController(int n, const JointTorqueControllerParams& params)
    : params_(params) {
  params.Validate(ParamPath("torque controller"), {n});
  dtau_.setZero(n);
  tau_prev_.setZero(n);
}

void JointTorqueController::Reset(ConstRefVectorX tau) {
  tau_prev_ = tau;
  dtau_.setZero();
  have_prev_ = true;
}

void JointTorqueController::UpdateTorqueRate(ConstRefVectorX tau, ConstRefVectorX dtau_measured,
                                             double dt) {
  if (params_.dtau_filter_cutoff_hz <= 0.0) {
    dtau_ = dtau_measured;
    return;
  }
  if (!have_prev_ || dt <= 0.0) {
    tau_prev_ = tau;
    have_prev_ = true;
    return;
  }
  // First-order filtered difference (bilinear-free, exact for a first-order lag on the
  // backward difference): dtau += a ((tau - tau_prev)/dt - dtau), a = 1 - exp(-w dt).
  const double w = 2.0 * 3.14159265358979323846 * params_.dtau_filter_cutoff_hz;
  const double a = 1.0 - std::exp(-w * dt);
  dtau_ += a * ((tau - tau_prev_) / dt - dtau_);
  tau_prev_ = tau;
}

void JointTorqueController::Compute(ConstRefVectorX tau_d, ConstRefVectorX tau,
                                    ConstRefVectorX tau_f_hat, RefVectorX u) const {
  // (11) torque controller
  u.array() = params_.k_T.array() * (tau_d - tau).array() - params_.k_S.array() * dtau_.array() +
              tau_d.array() + tau_f_hat.array();
}

double JointTorqueController::BlockedLinkFrequency(int j, double K, double B) const {
  return std::sqrt((1.0 + params_.k_T[j]) * K / B);
}

double JointTorqueController::BlockedLinkDamping(int j, double K, double B, double k_D) const {
  return (params_.k_S[j] * K + k_D) / (2.0 * std::sqrt((1.0 + params_.k_T[j]) * K * B));
}

}  // namespace orbitank
