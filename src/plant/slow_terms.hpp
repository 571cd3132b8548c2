#pragma once
// Slow terms of the multirate step (docs/plant.md, "Integrator"). The rigid-body part of eq. (2),
//   nu_dot = M_s^-1(q) ([tau_B; tau] + sum_F J_F^T F_F - C_s(q, nu) nu - g(q)),          (2)
// is split into the forces, evaluated at every RK4 stage of the stiff part (tau of (3), the base
// torque, the scripted and the contact F_F), and what the slow motion of the links changes:
// M_s^-1, the bias and the wrench sites' Jacobians. The slow
// terms are evaluated at three nodes of the control period (start, middle, end; the last two at a
// predicted state) and interpolated quadratically in time by the RK4 stages of the stiff part
// (split_forward.hpp), so one period costs three mass-matrix factorizations instead of a full
// forward dynamics at every stage.
#include <array>
#include <vector>

#include "orbitank/common/eigen_types.hpp"

namespace orbitank::plant {

using RowMatrixX = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct PlantModel;
struct PlantData;

/// The slow terms at one state.
struct SlowNode {
  /// M_s^-1: its joint columns (nv x n), or all of it (nv x nv) when scripted wrenches act
  MatrixX Minv;
  VectorX a;                ///< M_s^-1 (-C_s nu - g)
  std::vector<Matrix6X> J;  ///< per wrench site: FrameJacobian, kWorld
  std::vector<Vector3> p;   ///< per wrench site: its origin, world
};

struct SlowTerms {
  std::array<SlowNode, 3> node;  ///< at t0, t0 + H / 2, t0 + H
  double t0 = 0.0;
  double H = 1.0;
  int nodes = 1;       ///< nodes in use: 1 frozen at node 0 (the predictor), 3 quadratic
  bool carry = false;  ///< node 2 may serve as the next period's node 0 (set by Plant::Step)
  MatrixX chol;        ///< scratch: the Cholesky factor of M_s at a node (nv x nv)
  RowMatrixX rhs;      ///< scratch: the right-hand sides of a node's solve

  /// sum_k w_k (a_k + Minv_k f) over the nodes in use into ddq (f: n or nv entries, as Minv).
  void Acceleration(const double w[3], const VectorX& f, VectorX* ddq) const;

  /// Lagrange weights of the nodes at time t.
  void Weights(double t, double w[3]) const;
};

/// True when the stages need all of M_s^-1 (wrenches or a base torque act), not only its joint
/// columns.
bool FullInverse(const PlantModel& m);

/// Sizes the nodes (at construction).
void SizeSlowTerms(const PlantModel& m, SlowTerms* st);

/// Node 0 at the current state (or the last period's end node), a predictor over the period
/// (PredictPeriod: one RK4 step with the terms frozen at node 0 and its Hermite midpoint; the
/// state and step info are restored afterwards), nodes 1 and 2 at the predicted states. No
/// allocation.
void PrepareSlowTerms(const PlantModel& m, PlantData* d);

}  // namespace orbitank::plant
