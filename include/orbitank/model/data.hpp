// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Results and scratch of the rigid-body algorithms for one Model. Every buffer is sized in the
// constructor; after that no algorithm allocates. Fields are grouped by the algorithm that
// fills them. Frames: W world/inertial, B base body, i body i, F a named frame (docs/notation.md).
//
// Model-derived constants (body inertias about the body origin, joint placements, axis kinds,
// the dof tree) are cached here at construction: build a new Data (or call
// RefreshModelConstants) after changing a Model's inertias, axes or placements. Gravity and the
// fixed-base pose are read from the Model at every call.
#include <vector>

#include <Eigen/Cholesky>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"
#include "orbitank/spatial/inertia.hpp"
#include "orbitank/spatial/pose.hpp"

namespace orbitank {

struct Data {
  explicit Data(const Model& model);
  /// Re-reads the cached model constants (same sizes required; allocates nothing).
  void RefreshModelConstants(const Model& model);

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
  MatrixX M_sigma;               ///< reduced joint inertia M + extra - M_c^T M_b^-1 M_c (n x n), eq. (22)
  Matrix6X J_gen;                ///< generalized Jacobian J_m - J_b M_b^-1 M_c of the TCP (6 x n)
  Matrix6 Lambda_sigma = Matrix6::Zero();  ///< (J_gen M_sigma^-1 J_gen^T)^-1, eq. (24)

  // --- cached model constants (see the file comment) ------------------------------------------
  std::vector<spatial::Inertia> body_inertia;  ///< inertia of each body about its origin (size nbodies)
  std::vector<Pose> X_PJ;        ///< joint placements as Pose (size nbodies)
  std::vector<int> axis_kind;    ///< spatial::ClassifyAxis of each joint axis (size nbodies)
  std::vector<int> dof_parent;   ///< parent dof of each dof in the kinematic tree, -1 at the root (nv)

  // --- scratch (owned by the algorithms) -----------------------------------------------------
  std::vector<Pose> X_PB;        ///< pose of body i in its parent (last kinematics pass)
  std::vector<Pose> X_W;         ///< pose of body i in the world (last kinematics pass)
  Matrix6X J_scratch;            ///< 6 x nv
  std::vector<Vector6> A_B;      ///< body accelerations (size nbodies)
  std::vector<Vector6> F_B;      ///< body forces (size nbodies)
  std::vector<spatial::Inertia> I_C;  ///< composite inertias (size nbodies)
  std::vector<Matrix6> U_tmp;    ///< ABA: articulated inertias (size nbodies)
  std::vector<Vector6> aba_U;    ///< ABA: U_i = IA_i S_i (size nbodies)
  VectorX aba_Dinv;              ///< ABA: 1 / (S_i^T U_i) (nv)
  VectorX aba_u;                 ///< ABA: tau_i - S_i^T pA_i (nv)
  std::vector<Vector6> S;        ///< joint motion subspace in body frame (size nbodies)
  VectorX v_last;                ///< v of the last ForwardKinematics(q, v) (nv), for FrameJdotV
  VectorX tmp_nv;
  MatrixX tmp_nvnv;              ///< forward dynamics: tree-sparse L^T D L factor of M
  Matrix6X Mbinv_Mc;             ///< M_b^-1 M_c (6 x n)
  MatrixX Y_n6;                  ///< L_sigma^-1 J_gen^T (n x 6)
  Eigen::LLT<Matrix6> llt_Mb;
  Eigen::LLT<MatrixX> llt_sigma;
  Eigen::LDLT<Matrix6> ldlt_lambda;
};

}  // namespace orbitank
