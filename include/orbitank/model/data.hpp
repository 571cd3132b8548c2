#pragma once
// Results and scratch of the rigid-body algorithms for one Model. Every buffer is sized in the
// constructor; after that no algorithm allocates. Fields are grouped by the algorithm that
// fills them. Frames: W world/inertial, B base body, i body i, F a named frame (docs/notation.md).
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

struct Data {
  explicit Data(const Model& model);

  // --- ForwardKinematics(q) -------------------------------------------------------------
  std::vector<Isometry3> X_WB;   ///< pose of each body in the world (size nbodies)
  std::vector<Isometry3> X_WF;   ///< pose of each named frame in the world (size frames)
  // --- ForwardKinematics(q, v) additionally -------------------------------------------------
  std::vector<Vector6> V_B;      ///< body spatial velocity [v_i; omega_i] in body frame i (size nbodies)

  // --- Crba -------------------------------------------------------------------------------
  MatrixX M;                     ///< joint-space mass matrix M_s (nv x nv), both triangles filled, eq. (4)

  // --- NonLinearEffects / Rnea -----------------------------------------------------------------
  VectorX nle;                   ///< C_s(q, v) v + g(q) (nv)
  VectorX tau;                   ///< Rnea result (nv)

  // --- ForwardDynamics -------------------------------------------------------------------------
  VectorX ddq;                   ///< generalized acceleration (nv)

  // --- Momentum / energy -----------------------------------------------------------------------
  Vector6 h_W = Vector6::Zero(); ///< total [linear momentum; angular momentum about the world origin], world axes
  Vector3 com_W = Vector3::Zero();   ///< centre of mass of the whole system, world
  double mass_total = 0.0;
  double kinetic_energy = 0.0;

  // --- ComputeReducedDynamics (floating base, zero momentum), eqs. (21)-(24) -----------------
  // Blocks of M_s (4): M_b (6x6), M_c (6xn), M (nxn) are views of M; these are the derived ones.
  MatrixX M_sigma;               ///< reduced joint inertia M - M_c^T M_b^-1 M_c (n x n), eq. (22) with B := 0
  Matrix6X J_gen;                ///< generalized Jacobian J_m - J_b M_b^-1 M_c of the TCP (6 x n)
  Matrix6 Lambda_sigma = Matrix6::Zero();  ///< (J_gen M_sigma^-1 J_gen^T)^-1, eq. (24)

  // --- scratch (owned by the algorithms) -----------------------------------------------------
  Matrix6X J_scratch;            ///< 6 x nv
  std::vector<Vector6> A_B;      ///< body accelerations (size nbodies)
  std::vector<Vector6> F_B;      ///< body forces (size nbodies)
  std::vector<Matrix6> I_C;      ///< composite / articulated inertias (size nbodies)
  std::vector<Matrix6> U_tmp;    ///< ABA scratch (size nbodies)
  std::vector<Vector6> S;        ///< joint motion subspace in body frame (size nbodies)
  VectorX tmp_nv;
  MatrixX tmp_nvnv;
};

}  // namespace orbitank
