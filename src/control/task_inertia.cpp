#include "orbitank/control/task_inertia.hpp"

#include <cmath>

#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"

namespace orbitank {

void TaskInertia::Configure(const Matrix6& lambda_inv_reference, double floor) {
  ORBITANK_THROW_UNLESS(floor > 0.0 && floor < 1.0, "singularity_floor must be in (0, 1), got ",
                        floor);
  ORBITANK_THROW_UNLESS(lambda_inv_reference.allFinite(),
                        "task inertia: J M^-1 J^T at the reference pose is not finite");
  const double s_t = lambda_inv_reference.topLeftCorner<3, 3>().trace() / 3.0;
  const double s_r = lambda_inv_reference.bottomRightCorner<3, 3>().trace() / 3.0;
  ORBITANK_THROW_UNLESS(s_t > 0.0 && s_r > 0.0,
                        "task inertia: J M^-1 J^T at the reference pose is not positive definite");
  Vector6 d;
  d << Vector3::Constant(1.0 / std::sqrt(s_t)), Vector3::Constant(1.0 / std::sqrt(s_r));
  const Matrix6 A = d.asDiagonal() * lambda_inv_reference * d.asDiagonal();
  const Eigen::SelfAdjointEigenSolver<Matrix6> es(A, Eigen::EigenvaluesOnly);
  const double mu_ref = es.eigenvalues()[0];
  ORBITANK_THROW_UNLESS(es.info() == Eigen::Success && mu_ref > 1e-12,
                        "task inertia: the reference pose is singular (smallest normalized "
                        "eigenvalue of J M^-1 J^T ",
                        mu_ref, ")");
  scale_ = d / std::sqrt(mu_ref);
  floor_ = floor;
  Reset();
}

bool TaskInertia::Compute(const Matrix6& lambda_inv) {
  const auto S = scale_.asDiagonal();
  Matrix6 A;
  A.noalias() = S * lambda_inv * S;
  if (!eig_normalized_.Compute(A)) return false;
  const Vector6& mu = eig_normalized_.eigenvalues();
  measure_ = mu.minCoeff();
  singular_ = measure_ < floor_;
  sweeps_ = eig_normalized_.last_sweeps();
  // Not singular: Lambda^-1 unchanged (the same numbers as without a floor).
  Matrix6 L = lambda_inv;
  if (singular_) {
    const Matrix6& V = eig_normalized_.eigenvectors();
    const Vector6 inv_s = scale_.cwiseInverse();
    A.noalias() = V * mu.cwiseMax(floor_).asDiagonal() * V.transpose();
    L.noalias() = inv_s.asDiagonal() * A * inv_s.asDiagonal();
  }
  if (!eig_.Compute(L)) return false;
  sweeps_ += eig_.last_sweeps();
  // Floored, the normalized matrix is >= floor, so L is positive definite; the guard keeps a
  // rounding-level negative eigenvalue of a not-floored L from producing a NaN root.
  const Vector6 lam = eig_.eigenvalues().cwiseMax(1e-300);
  lambda_inv_min_ = lam.minCoeff();
  const Matrix6& W = eig_.eigenvectors();
  Lambda_.noalias() = W * lam.cwiseInverse().asDiagonal() * W.transpose();
  Lambda_sqrt_.noalias() = W * lam.cwiseSqrt().cwiseInverse().asDiagonal() * W.transpose();
  return true;
}

void TaskInertia::Reset() {
  eig_normalized_.Reset();
  eig_.Reset();
}

}  // namespace orbitank
