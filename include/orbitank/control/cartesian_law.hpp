// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The two Cartesian impedance laws (docs/controllers.md, "The laws (27) and (36)"):
//  kFloatingBase27 - the full floating-base law (27) on the zero-momentum reduced model
//    (floating_base_law.hpp);
//  kFixedBaseP4_36 - the tank law (36) under assumption P.4, base treated as fixed
//    (fixed_base_law.hpp).
// Both apply the same wrench (cartesian_impedance_controller.hpp); they differ in the task model
// they work in: the inertia M and Jacobian J of the task, and how the drift x_dd0 of Phi
// (task_drift.hpp) couples the base. A CartesianLawModel is that difference, chosen once at
// configuration by MakeCartesianLaw. On a fixed-base model the two laws coincide.
#include <memory>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

enum class CartesianLaw { kFloatingBase27, kFixedBaseP4_36 };
constexpr EnumTable<CartesianLaw, 2> EnumNamesOf(CartesianLaw) {
  return {{{"p4", CartesianLaw::kFixedBaseP4_36}, {"full", CartesianLaw::kFloatingBase27}}};
}

/// The task model of a Cartesian law. Stateless after construction; all methods allocate
/// nothing.
class CartesianLawModel {
 public:
  virtual ~CartesianLawModel() = default;

  /// The law this model implements (kFixedBaseP4_36 also for a fixed-base model, where the
  /// two laws are the same).
  virtual CartesianLaw law() const = 0;
  /// Leading velocity coordinates the law holds at zero: the base twist under P.4 (29), else 0.
  virtual int held_dofs() const = 0;
  /// Task inertia M (n x n, with the shaped motor inertia b_theta on its diagonal) and task
  /// Jacobian J (6 x n) at the model rate, from data after Crba and ForwardKinematics at the same
  /// q and the world TCP Jacobian J_full (6 x nv). May write the reduced terms of data.
  virtual void TaskModel(const Model& model, Data& data, const Matrix6X& J_full,
                         const VectorX& b_theta, MatrixX& M, Matrix6X& J) const = 0;
  /// xdd0 = -J (M')^-1 b, the drift x_dd0 without J_dot v, from the velocity products b = C_s v
  /// (16, size nv) and the task terms of TaskModel at the same q: JMinv = J M^-1 (6 x n).
  /// tmp_n: scratch of size n.
  virtual void BiasDrift(const Data& data, const VectorX& b, const Matrix6X& J_full,
                         const Matrix6X& JMinv, VectorX& tmp_n, Vector6& xdd0) const = 0;
};

/// The task model of `law` for `model`: (27) needs a floating base; a fixed-base model gets the
/// fixed-base model for either law.
std::unique_ptr<const CartesianLawModel> MakeCartesianLaw(CartesianLaw law, const Model& model);

}  // namespace orbitank
