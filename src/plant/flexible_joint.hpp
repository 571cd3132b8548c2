#pragma once
// The elastic joint of eq. (3) with optional physical damping:
//   tau = K (theta - q) + D_j (dtheta - dq)                                          (3)
// K and D_j diagonal, link-side units. The damping power (dtheta - dq)^T D_j (dtheta - dq) is
// dissipated; 1/2 (theta - q)^T K (theta - q) is stored.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank::plant {

class FlexibleJoint {
 public:
  FlexibleJoint() = default;
  /// stiffness K and damping D_j per joint (size n).
  FlexibleJoint(const VectorX& stiffness, const VectorX& damping);

  int size() const { return static_cast<int>(stiffness_.size()); }
  const VectorX& stiffness() const { return stiffness_; }
  const VectorX& damping() const { return damping_; }

  /// tau_j of (3) for joint j: the one place where the formula is written.
  double Torque(int j, double theta, double q, double dtheta, double dq) const {
    return stiffness_[j] * (theta - q) + damping_[j] * (dtheta - dq);
  }
  /// d/dt of (3) for joint j: K (dtheta - dq) + D_j (ddtheta - ddq).
  double TorqueRate(int j, double dtheta, double dq, double ddtheta, double ddq) const {
    return Torque(j, dtheta, dq, ddtheta, ddq);
  }
  /// tau of (3). q, dq are the link joint coordinates (size n). No allocation.
  void Torque(ConstRefVectorX theta, ConstRefVectorX q, ConstRefVectorX dtheta, ConstRefVectorX dq,
              RefVectorX tau) const;
  /// Spring potential 1/2 (theta - q)^T K (theta - q).
  double Potential(ConstRefVectorX theta, ConstRefVectorX q) const;
  /// Damping power (dtheta - dq)^T D_j (dtheta - dq) >= 0.
  double DampingPower(ConstRefVectorX dtheta, ConstRefVectorX dq) const;

 private:
  VectorX stiffness_;
  VectorX damping_;
};

}  // namespace orbitank::plant
