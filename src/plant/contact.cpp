#include "contact.hpp"

#include <algorithm>
#include <cmath>

namespace orbitank::plant {

ContactForce EvaluateContact(const ContactLaw& law, double penetration, const Vector3& normal_W,
                             const Vector3& v_rel_W) {
  ContactForce out;
  if (!(penetration > 0.0)) return out;
  out.active = true;
  out.penetration = penetration;
  const double d_dot = -normal_W.dot(v_rel_W);
  const double spring = law.stiffness * penetration;
  const double ramp =
      law.damping_depth > 0.0 ? std::min(1.0, penetration / law.damping_depth) : 1.0;
  const double f_n = std::max(0.0, spring + law.damping * ramp * d_dot);
  const Vector3 v_t = v_rel_W + d_dot * normal_W;  // tangential part of v_rel
  Vector3 f_t = Vector3::Zero();
  if (law.friction > 0.0 && f_n > 0.0) {
    const double speed = std::sqrt(v_t.squaredNorm() + law.slip_velocity * law.slip_velocity);
    f_t = (-law.friction * f_n / speed) * v_t;
  }
  out.force_W = f_n * normal_W + f_t;
  out.potential = 0.5 * spring * penetration;
  out.dissipation = (f_n - spring) * d_dot - f_t.dot(v_t);
  return out;
}

ContactForce WallContactForce(const WallContact& wall, const Vector3& p_W, const Vector3& v_W) {
  const double penetration = -(p_W - wall.point_W).dot(wall.normal_W);
  return EvaluateContact(wall.law, penetration, wall.normal_W, v_W);
}

ContactForce SphereContactForce(const ContactLaw& law, double radius, const Vector3& c_W,
                                const Vector3& v_c_W, const Vector3& w_W, const Vector3& p_W,
                                const Vector3& v_W) {
  const Vector3 r = p_W - c_W;
  const double dist = r.norm();
  const double penetration = radius - dist;
  if (!(penetration > 0.0) || dist <= 0.0) return ContactForce{};
  const Vector3 n = r / dist;
  const Vector3 v_obstacle = v_c_W + w_W.cross(r);  // material point of the target at p_W
  return EvaluateContact(law, penetration, n, v_W - v_obstacle);
}

}  // namespace orbitank::plant
