// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Task model of the tank law (36) under assumption P.4 (29): the base is treated as fixed
// (x_b const, its twist and acceleration zero, its pose as measured), so the task works on the
// arm alone (30):
//   M_task = M + B_theta (the arm block of M_s plus (I + K_T)^-1 B, (13)),   J_task = J_m,
//   x_dd0  = J_dot q_dot - J_m (M + B_theta)^-1 b_m                               (20)
// On a fixed-base model this is also the law (27) (there is no base to reduce).
#include "orbitank/control/cartesian_law.hpp"

namespace orbitank {

class FixedBaseLaw final : public CartesianLawModel {
 public:
  /// held_dofs: the base's velocity coordinates (6 on a floating model, 0 on a fixed one).
  explicit FixedBaseLaw(int held_dofs) : held_dofs_(held_dofs) {}
  CartesianLaw law() const override { return CartesianLaw::kFixedBaseP4_36; }
  int held_dofs() const override { return held_dofs_; }
  void TaskModel(const Model& model, Data& data, const Matrix6X& J_full, const VectorX& b_theta,
                 MatrixX& M, Matrix6X& J) const override;
  void BiasDrift(const Data& data, const VectorX& b, const Matrix6X& J_full, const Matrix6X& JMinv,
                 VectorX& tmp_n, Vector6& xdd0) const override;

 private:
  int held_dofs_;
};

}  // namespace orbitank
