// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Task model of the full floating-base law (27): the zero-momentum reduction of the free-floating
// robot with the shaped motor inertia B_theta = (I + K_T)^-1 B (13),
//   M_sigma = M + B_theta - M_c^T M_b^-1 M_c                                  (22)
//   J_gen   = J_m - J_b M_b^-1 M_c            (generalized Jacobian, x_dot = J_gen q_dot)
// Lambda_sigma (24) and the projector N (23) follow from these in the controller. The drift of
// Phi (task_drift.hpp) keeps the base coupling:
//   x_dd0 = J_dot v - J_b M_b^-1 b_b - J_gen M_sigma^-1 (b_m - M_c^T M_b^-1 b_b).
#include "orbitank/control/cartesian_law.hpp"

namespace orbitank {

class FloatingBaseLaw final : public CartesianLawModel {
 public:
  CartesianLaw law() const override { return CartesianLaw::kFloatingBase27; }
  int held_dofs() const override { return 0; }
  void TaskModel(const Model& model, Data& data, const Matrix6X& J_full, const VectorX& b_theta,
                 MatrixX& M, Matrix6X& J) const override;
  void BiasDrift(const Data& data, const VectorX& b, const Matrix6X& J_full, const Matrix6X& JMinv,
                 VectorX& tmp_n, Vector6& xdd0) const override;
};

}  // namespace orbitank
