#pragma once
// Optional base attitude control: a reaction-wheel-like PD law on the base attitude
// ("actively compensated by satellite", assumption P.4 of the paper), off by default:
//   tau_B = sat( -kp * log(R_ref^T R_WB) - kd * omega_B ),  per-axis |tau_B,k| <= max_torque_k
// tau_B is a pure torque on the base in base axes. It is evaluated once per control tick and
// held (zero-order hold, like a digital attitude controller). The wheels are not modelled.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/plant/plant_options.hpp"

namespace orbitank::plant {

class BaseAttitudeControl {
 public:
  BaseAttitudeControl() = default;
  /// Throws ConfigError on negative gains or limits.
  explicit BaseAttitudeControl(const BaseAttitudeControlOptions& options);

  bool enabled() const { return options_.enabled; }
  /// Sets the reference from the options, or to R_WB when use_initial_attitude.
  void Reset(const Matrix3& R_WB);
  /// Torque for the current attitude and base angular velocity (base axes); *saturated set if
  /// clipped.
  Vector3 Torque(const Matrix3& R_WB, const Vector3& omega_B, bool* saturated) const;
  const Matrix3& reference() const { return R_ref_; }

 private:
  BaseAttitudeControlOptions options_;
  Matrix3 R_ref_ = Matrix3::Identity();
};

/// log of a rotation as a rotation vector (angle in [0, pi]).
Vector3 RotationLog(const Matrix3& R);

}  // namespace orbitank::plant
