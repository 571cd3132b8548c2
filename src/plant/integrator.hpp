#pragma once
// Fixed-step 4th-order Runge-Kutta on a product of Lie groups and vector spaces, in the
// Runge-Kutta-Munthe-Kaas form (docs/plant.md, "Integrator").
//
// The state is written in local coordinates x around the state y0 at the start of the step
// (x = 0 is y0): vector parts add (y = y0 + x), a rigid-body pose block composes on the right,
// X = X0 exp(xi) (body-fixed twist coordinates xi = [rho; phi]). The system returns, for each pose
// block, the body twist V at the stage; the integrator turns it into the rate of the local
// coordinates with the inverse differential of the exponential map,
//   xi_dot = dexp^-1_{-xi}(V) = V + 1/2 ad_xi V + 1/12 ad_xi^2 V - 1/720 ad_xi^4 V + O(xi^6),
// which keeps the classical 4th order for the rotation and translation too (a plain
// "xi = h * sum b_i V_i" would be 2nd order only). ad is the se(3) adjoint for kSe3 blocks
// (exp of SE(3), as Pinocchio's free-flyer) and the so(3) one plus a rotated translation for
// kSo3R3 blocks (X0 exp: R = R0 exp(phi), p = p0 + R0 rho).
#include <vector>

#include "orbitank/common/eigen_types.hpp"

namespace orbitank::plant {

enum class PoseChart {
  kSe3,   ///< local pose coordinates through the SE(3) exponential
  kSo3R3  ///< R = R0 exp(phi), p = p0 + R0 rho (rotation and translation separately)
};

struct PoseBlock {
  int offset = 0;  ///< index of the 6 local coordinates [rho; phi] in the state vector
  PoseChart chart = PoseChart::kSe3;
};

/// The right-hand side, in local coordinates around the step's start state.
class OdeSystem {
 public:
  virtual ~OdeSystem() = default;
  /// dx = d/dt of the state at time t and local coordinates x; for each pose block dx holds the
  /// body twist [v; omega] (the integrator applies dexp^-1). Must not allocate.
  virtual void Derivative(double t, const VectorX& x, VectorX& dx) = 0;
};

class LieRk4 {
 public:
  LieRk4() = default;
  LieRk4(int dim, std::vector<PoseBlock> blocks);

  /// One RKMK4 step of size h from x = 0 at time t0; the end state's local coordinates are in
  /// increment(). No allocation.
  void Step(OdeSystem& system, double t0, double h);
  const VectorX& increment() const { return increment_; }
  /// After Step: the local coordinates at t0 + h / 2 of the cubic Hermite interpolant through
  /// both ends and their rates (one more evaluation, at the end), error O(h^4). No allocation.
  void Midpoint(OdeSystem& system, double t0, double h, VectorX* x_mid);
  int dim() const { return static_cast<int>(increment_.size()); }

 private:
  void Correct(const VectorX& x, VectorX& k) const;

  std::vector<PoseBlock> blocks_;
  VectorX k_[4];
  VectorX x_;
  VectorX increment_;
};

/// xi_dot = dexp^-1_{-xi}(V) for the given chart (see the file comment).
Vector6 LocalRate(PoseChart chart, const Vector6& xi, const Vector6& V);

/// exp of body coordinates xi = [rho; phi]: X0 exp(xi) = (R0 dR, p0 + R0 dp).
void PoseExp(PoseChart chart, const Vector6& xi, Matrix3* dR, Vector3* dp);

/// Rotation matrix exp([phi]x) (Rodrigues).
Matrix3 So3Exp(const Vector3& phi);

}  // namespace orbitank::plant
