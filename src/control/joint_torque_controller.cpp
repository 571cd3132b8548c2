#include "orbitank/control/joint_torque_controller.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

JointTorqueController::JointTorqueController(int n, const JointTorqueControllerParams& params)
    : params_(params) {
  ORBITANK_THROW_UNLESS(params.k_T.size() == n, "torque controller: k_T has size ", params.k_T.size(),
                        ", expected ", n, " (one per joint)");
  ORBITANK_THROW_UNLESS(params.k_S.size() == n, "torque controller: k_S has size ", params.k_S.size(),
                        ", expected ", n);
  for (int j = 0; j < n; ++j) {
    ORBITANK_THROW_UNLESS(std::isfinite(params.k_T[j]) && params.k_T[j] > -1.0,
                          "torque controller: k_T[", j, "] = ", params.k_T[j],
                          " must be finite and > -1 (B_theta = B/(1+k_T) > 0)");
    ORBITANK_THROW_UNLESS(std::isfinite(params.k_S[j]) && params.k_S[j] >= 0.0,
                          "torque controller: k_S[", j, "] = ", params.k_S[j], " must be >= 0");
  }
  ORBITANK_THROW_UNLESS(std::isfinite(params.dtau_filter_cutoff_hz) && params.dtau_filter_cutoff_hz >= 0.0,
                        "torque controller: dtau_filter_cutoff_hz must be >= 0");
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
