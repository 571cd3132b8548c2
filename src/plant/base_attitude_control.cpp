#include "base_attitude_control.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank::plant {

Vector3 RotationLog(const Matrix3& R) {
  Quaternion qr(R);
  if (qr.w() < 0.0) qr.coeffs() = -qr.coeffs();  // shortest rotation (hemisphere w >= 0)
  const double s = qr.vec().norm();
  if (s < 1e-12) return 2.0 * qr.vec();
  const double angle = 2.0 * std::atan2(s, qr.w());
  return (angle / s) * qr.vec();
}

BaseAttitudeControl::BaseAttitudeControl(const BaseAttitudeControlOptions& options)
    : options_(options) {
  options.Validate(ParamPath("plant.base_attitude_control"));
}

void BaseAttitudeControl::Reset(const Matrix3& R_WB) {
  R_ref_ = options_.use_initial_attitude ? R_WB : options_.reference.toRotationMatrix();
}

Vector3 BaseAttitudeControl::Torque(const Matrix3& R_WB, const Vector3& omega_B,
                                    bool* saturated) const {
  if (!options_.enabled) return Vector3::Zero();
  const Vector3 e = RotationLog(R_ref_.transpose() * R_WB);  // attitude error in base axes
  Vector3 tau = -options_.kp * e - options_.kd * omega_B;
  for (int k = 0; k < 3; ++k) {
    const double lim = options_.max_torque[k];
    if (std::abs(tau[k]) > lim) {
      tau[k] = std::clamp(tau[k], -lim, lim);
      *saturated = true;
    }
  }
  return tau;
}

}  // namespace orbitank::plant
