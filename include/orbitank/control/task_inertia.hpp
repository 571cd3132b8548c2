// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Singularity-robust task inertia Lambda = (J M^-1 J^T)^-1 of (24) and its symmetric root, with
// a floor in consistent units (docs/controllers.md, "Singularities"; docs/interpretation.md
// #singularity-floor).
//
// Why not a floor on the eigenvalues of J M^-1 J^T itself: that matrix mixes 1/kg (translation),
// 1/(kg m) and 1/(kg m^2) (rotation), so one number in 1/kg has no meaning on its rotational
// directions, and it is an absolute apparent mass: tuned for one robot on one base, it clamps
// another (a 40 kg bus makes the real apparent mass of the same arm 47-130 kg, beyond a 100 kg
// floor). Here the matrix is first made dimensionless with the robot's own scale at a reference
// pose (its home): A = S J M^-1 J^T S, S = diag(s_t^-1/2 I3, s_r^-1/2 I3) / sqrt(mu_ref), with
// s_t, s_r the mean eigenvalues of the translational and rotational blocks at the reference
// (i.e. rotations measured in the length L = sqrt(s_t / s_r) of the robot's own inertia) and
// mu_ref the smallest eigenvalue of the block-normalized reference, so A = 1 in its weakest
// direction at the reference. The floor is a fraction of that: eig(A) >= floor means "no
// direction's apparent inertia beyond 1/floor times the reference's largest". Both blocks'
// traces are invariant under world rotations, so the scale is a property of the robot, not of
// where it points. Compute allocates nothing.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/jacobi_eigen.hpp"

namespace orbitank {

class TaskInertia {
 public:
  /// The scale from Lambda^-1 at the reference pose and the floor (0 < floor < 1). Throws
  /// ConfigError if the reference is not symmetric positive definite (a singular home pose).
  void Configure(const Matrix6& lambda_inv_reference, double floor);
  /// Lambda and Lambda^1/2 from Lambda^-1 = J M^-1 J^T (eigenvalues of the normalized matrix
  /// floored). Returns false if it is not finite or the eigen sweeps did not converge.
  bool Compute(const Matrix6& lambda_inv);
  /// Forget the eigen warm starts (after a failed model update).
  void Reset();

  const Matrix6& Lambda() const { return Lambda_; }
  const Matrix6& LambdaSqrt() const { return Lambda_sqrt_; }
  /// Smallest eigenvalue of the normalized Lambda^-1 before the floor (1 at the reference pose,
  /// 0 at a singularity): the singularity measure.
  double measure() const { return measure_; }
  bool singular() const { return singular_; }                ///< the floor was active
  double lambda_inv_min() const { return lambda_inv_min_; }  ///< min eig of Lambda^-1 in use
  int sweeps() const { return sweeps_; }                     ///< Jacobi sweeps of the last Compute
  const Vector6& scale() const { return scale_; }            ///< S (diagonal)

 private:
  Vector6 scale_ = Vector6::Ones();
  double floor_ = 0.0;
  JacobiEigen6 eig_normalized_, eig_;  // both warm-started from the previous model update
  Matrix6 Lambda_ = Matrix6::Identity(), Lambda_sqrt_ = Matrix6::Identity();
  double measure_ = 1.0, lambda_inv_min_ = 0.0;
  bool singular_ = false;
  int sweeps_ = 0;
};

}  // namespace orbitank
