#include "flexible_joint.hpp"

namespace orbitank::plant {

FlexibleJoint::FlexibleJoint(const VectorX& stiffness, const VectorX& damping)
    : stiffness_(stiffness), damping_(damping) {}

void FlexibleJoint::Torque(ConstRefVectorX theta, ConstRefVectorX q, ConstRefVectorX dtheta,
                           ConstRefVectorX dq, RefVectorX tau) const {
  for (int j = 0; j < size(); ++j) tau[j] = Torque(j, theta[j], q[j], dtheta[j], dq[j]);
}

double FlexibleJoint::Potential(ConstRefVectorX theta, ConstRefVectorX q) const {
  double e = 0.0;
  for (int j = 0; j < size(); ++j) {
    const double d = theta[j] - q[j];
    e += 0.5 * stiffness_[j] * d * d;
  }
  return e;
}

double FlexibleJoint::DampingPower(ConstRefVectorX dtheta, ConstRefVectorX dq) const {
  double p = 0.0;
  for (int j = 0; j < size(); ++j) {
    const double d = dtheta[j] - dq[j];
    p += damping_[j] * d * d;
  }
  return p;
}

}  // namespace orbitank::plant
