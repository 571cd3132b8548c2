// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Model-based gravity compensation of the link-side estimate (fixed-base ground test, where the
// model has gravity; in orbit g = 0 and this adds nothing):
//
//   tau_d = J^T F_c + N tau_n + g(q_hat)                       (13a) with (4)'s g of the model
//
// g(q_hat) is the gravity part of (4) at the link estimate q_hat = theta - K^-1 tau, evaluated
// at the model rate and held in between (docs/interpretation.md, "Gravity compensation"). It is
// added to tau_d after the projector N, so neither the task wrench nor the null-space torque
// has to hold the arm: the impedance's equilibrium, the tank's bookkeeping (which sees only the
// forces of (33)) and the null-space posture are those of the gravity-free case.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

class GravityCompensation {
 public:
  /// model: the controller's nominal model (by reference, must outlive this).
  explicit GravityCompensation(const Model& model);

  /// True if the model has gravity (otherwise torque() stays zero and Update does nothing).
  bool active() const { return active_; }
  /// g(q) of the arm joints (size njoints) at the full configuration q (size nq); the base
  /// coordinates of a floating model are left to the base. Allocation-free.
  void Update(ConstRefVectorX q);
  const VectorX& torque() const { return g_; }

 private:
  const Model& model_;
  Data data_;
  VectorX zero_v_, g_;
  bool active_ = false;
};

}  // namespace orbitank
