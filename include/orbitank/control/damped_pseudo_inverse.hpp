// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Singular-value damped pseudo-inverse of a 6 x n Jacobian (docs/controllers.md, "Inverse
// kinematics"):
//
//   J J^T = U diag(sigma_i^2) U^T,   J^+ = J^T U diag(1 / (sigma_i^2 + lambda_i^2)) U^T
//   lambda_i^2 = lambda_max^2 (1 - (sigma_i / epsilon)^2)  if sigma_i < epsilon, else 0
//
// Damping acts only on the directions whose singular value is below epsilon and vanishes
// continuously at sigma_i = epsilon, so away from singularities J J^+ = I exactly (no bias of the
// goal) while near one dq stays bounded (|dq| <= |x| / (2 lambda_max) in the worst direction).
// The decomposition is warm-started Jacobi (jacobi_eigen.hpp): allocation-free.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/jacobi_eigen.hpp"

namespace orbitank {

class DampedPseudoInverse {
 public:
  /// Decomposes J J^T (J: 6 x n; a zero column removes that joint). lambda_max > 0, epsilon > 0.
  /// Returns false if J is not finite (then Solve gives 0).
  bool Compute(const Eigen::Ref<const Matrix6X>& J, double lambda_max, double epsilon);
  /// dq = J^+ x (J of the last Compute). Allocation-free.
  void Solve(const Eigen::Ref<const Matrix6X>& J, const Vector6& x, RefVectorX dq) const;
  /// Smallest singular value of the last J.
  double min_singular_value() const { return sigma_min_; }
  /// True if some direction was damped (sigma_min < epsilon).
  bool damped() const { return damped_; }

 private:
  JacobiEigen6 eig_;
  Matrix6 W_ = Matrix6::Zero();  // U diag(1 / (sigma^2 + lambda^2)) U^T
  double sigma_min_ = 0.0;
  bool damped_ = false, ok_ = false;
};

}  // namespace orbitank
