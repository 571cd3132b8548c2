#pragma once
// A free-floating rigid body integrated beside the robot (the target of PlantOptions::target):
// pose X_WT = (R, p) of its centre of mass and body twist V = [v; omega] (body axes). Its
// Newton-Euler equations about the COM, body axes, are
//   m (v_dot + omega x v) = f_b,   I omega_dot + omega x I omega = n_b.
// In the RK step its local coordinates are [xi (6); dV (6)]: the pose X = X0 exp(xi) (SE(3)
// chart) and the twist V = V0 + dV.
#include "integrator.hpp"
#include "orbitank/common/eigen_types.hpp"

namespace orbitank::plant {

/// Pose and twist of a free body.
struct BodyState {
  Vector3 p = Vector3::Zero();      ///< COM position, world [m]
  Matrix3 R = Matrix3::Identity();  ///< attitude R_WT
  Vector6 V = Vector6::Zero();      ///< [v; omega], body axes
};

class FreeBody {
 public:
  /// Chart of the pose block in the local state vector.
  static constexpr PoseChart kChart = PoseChart::kSe3;
  /// Local coordinates per body: 6 for the pose, 6 for the twist.
  static constexpr int kLocalSize = 12;

  /// mass > 0, inertia about the COM in body axes (symmetric positive definite).
  FreeBody(double mass, const Matrix3& inertia);

  double mass() const { return mass_; }
  const Matrix3& inertia() const { return inertia_; }

  /// The state at the local coordinates x.segment(offset, 12) around the origin x0.
  static void Compose(const BodyState& x0, const VectorX& x, int offset, BodyState* out);
  /// dx.segment(offset, 12): the body twist (the pose block's rate, corrected by the integrator)
  /// and the twist rate, under the wrench [force; torque about the COM] (world axes) and gravity.
  void Rates(const BodyState& s, const Vector6& wrench_W, const Vector3& gravity, VectorX& dx,
             int offset) const;

  double KineticEnergy(const BodyState& s) const;
  /// -m g . p
  double GravityPotential(const BodyState& s, const Vector3& gravity) const;
  /// [linear; angular about the world origin] momentum, world axes.
  Vector6 Momentum(const BodyState& s) const;

 private:
  double mass_ = 1.0;
  Matrix3 inertia_ = Matrix3::Identity();
  Matrix3 inertia_inv_ = Matrix3::Identity();
};

}  // namespace orbitank::plant
