// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Warm-started cyclic Jacobi eigen-decomposition of a symmetric 6x6 matrix, A = V diag(mu) V^T.
//
// Why: the Cartesian law needs Lambda = (J M^-1 J^T)^-1 with clamped eigenvalues and the
// symmetric root Lambda^1/2 at the model rate. Between two model updates (0.75 ms) the matrix
// changes little, so starting from the previous eigenvectors leaves an almost diagonal matrix
// that one or two Jacobi sweeps finish to machine precision: several times faster than a cold
// tridiagonal QR solve (Eigen::SelfAdjointEigenSolver), and allocation-free. Jacobi converges
// from any start (quadratically near the end), so a bad or stale warm start costs sweeps, never
// accuracy; each call re-orthonormalizes the start so rounding does not accumulate over ticks.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

class JacobiEigen6 {
 public:
  /// Decomposes the symmetric part of A, starting from the eigenvectors of the previous call
  /// (identity on the first call or after Reset). Returns false if A is not finite or the sweeps
  /// did not converge (then eigenvectors()/eigenvalues() are not valid and the next call starts
  /// cold). Allocation-free.
  bool Compute(const Matrix6& A);
  /// Forget the warm start.
  void Reset();

  const Matrix6& eigenvectors() const { return V_; }  ///< orthonormal columns
  const Vector6& eigenvalues() const { return mu_; }  ///< unsorted, mu(i) belongs to column i
  int last_sweeps() const { return sweeps_; }         ///< sweeps the last Compute needed

  static constexpr int kMaxSweeps = 30;

 private:
  Matrix6 V_ = Matrix6::Identity();
  Matrix6 B_ = Matrix6::Identity();
  Vector6 mu_ = Vector6::Ones();
  int sweeps_ = 0;
};

}  // namespace orbitank
