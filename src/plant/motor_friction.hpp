#pragma once
// Motor friction tau_f of eq. (1), link-side units (docs/plant.md, "Friction"):
//   Stribeck curve    g(w) = tau_c + (tau_s - tau_c) exp(-(w / v_s)^2)
//   sliding friction  tau_f = g(w) sign(w) + d_v w
// Three formulations share the curve:
//  - kStickSlip: a hybrid stick/slip switch. A stuck motor is held (dtheta = 0, theta_dd = 0) by
//    the static friction tau_f = u - tau as long as |u - tau| <= tau_s; above it breaks away in the
//    direction of u - tau. A slipping motor keeps its direction within a substep; when its rate
//    reverses it sticks (or reverses if the load exceeds tau_s). This really holds at rest.
//  - kLuGre: bristle state z, z_dot = w - sigma0 |w| z / g(w),
//            tau_f = sigma0 z + sigma1 z_dot + d_v w (Canudas de Wit et al. 1995).
//  - kSmooth: g(w) tanh(w / v_eps) + d_v w; only drags, creeps under a constant load.
#include <vector>

#include "orbitank/plant/plant_options.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank::plant {

enum class FrictionLaw { kNone, kStickSlip, kLuGre, kSmooth };

/// One drive's friction law and parameters (already scaled by the perturbation).
struct MotorFrictionParams {
  FrictionLaw law = FrictionLaw::kNone;
  FrictionParams curve;           ///< the drive's (JointDrive::friction); its kind is not used
  double smooth_velocity = 1e-3;  ///< v_eps of kSmooth (PlantOptions::smooth_friction_velocity)
};

class MotorFriction {
 public:
  MotorFriction() = default;
  /// Picks the law per drive from the options; throws ConfigError on inconsistent parameters.
  MotorFriction(const std::vector<JointDrive>& drives, const PlantOptions& options);

  int size() const { return static_cast<int>(params_.size()); }
  const MotorFrictionParams& params(int j) const { return params_[j]; }
  FrictionLaw law(int j) const { return params_[j].law; }
  /// True if joint j uses the hybrid stick/slip switch.
  bool hybrid(int j) const { return params_[j].law == FrictionLaw::kStickSlip; }

  /// Stribeck curve g(w) >= 0.
  double StribeckCurve(int j, double w) const;
  /// Sliding friction of a slipping stick/slip motor moving in direction s (+1 / -1) with rate w.
  double SlipTorque(int j, double w, double s) const;
  /// Smooth (tanh) friction at rate w.
  double SmoothTorque(int j, double w) const;
  /// LuGre: bristle rate z_dot and friction torque at rate w and bristle state z.
  void LuGre(int j, double w, double z, double* z_dot, double* torque) const;
  /// Bristle potential energy 1/2 sigma0 z^2 (LuGre only, else 0).
  double BristleEnergy(int j, double z) const;

 private:
  std::vector<MotorFrictionParams> params_;
};

}  // namespace orbitank::plant
