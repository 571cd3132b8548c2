#pragma once
// Compliant point contacts that produce the F_ext of eq. (2) (docs/plant.md, "Contact"), with
// the parameters of ContactLaw (plant/plant_options.hpp).
// A contact point (origin of a robot frame) against an obstacle surface with outward unit normal n:
//   penetration d >= 0, penetration rate d_dot = -n . v_rel (v_rel = robot point - obstacle point)
//   normal force   F_n = max(0, k d + c s(d) d_dot)     (spring-damper, never pulls)
//                  s(d) = min(1, d / d_c) ramps the damping in over the first d_c of penetration
//                  (damping_depth), so that F_n is continuous at touch-down (d_c = 0: s = 1)
//   friction       F_t = -mu F_n v_t / sqrt(|v_t|^2 + v_slip^2)  (regularized Coulomb)
//   force on the robot F = F_n n + F_t, on the obstacle -F at the same point.
// Energy: stored 1/2 k d^2; dissipated (F_n - k d) d_dot - F_t . v_t >= 0, so that
//   power into the bodies + d/dt(1/2 k d^2) + dissipation = 0.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/plant/plant_options.hpp"

namespace orbitank::plant {

struct ContactForce {
  bool active = false;
  Vector3 force_W = Vector3::Zero();  ///< on the robot point, world axes
  double penetration = 0.0;
  double potential = 0.0;    ///< 1/2 k d^2
  double dissipation = 0.0;  ///< power dissipated [W], >= 0
};

/// The law above for a given penetration d (> 0 means touching), normal n and relative velocity.
ContactForce EvaluateContact(const ContactLaw& law, double penetration, const Vector3& normal_W,
                             const Vector3& v_rel_W);

/// Wall (half space through wall.point_W with outward normal wall.normal_W) against a point
/// at p_W moving with v_W.
ContactForce WallContactForce(const WallContact& wall, const Vector3& p_W, const Vector3& v_W);

/// Sphere of `radius` centred at c_W (target COM, moving with v_c_W and angular velocity w_W)
/// against a robot point p_W (radius tool_radius) moving with v_W.
ContactForce SphereContactForce(const ContactLaw& law, double radius, const Vector3& c_W,
                                const Vector3& v_c_W, const Vector3& w_W, const Vector3& p_W,
                                const Vector3& v_W);

}  // namespace orbitank::plant
