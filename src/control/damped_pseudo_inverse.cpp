#include "orbitank/control/damped_pseudo_inverse.hpp"

#include <algorithm>
#include <cmath>

namespace orbitank {

bool DampedPseudoInverse::Compute(const Eigen::Ref<const Matrix6X>& J, double lambda_max,
                                  double epsilon) {
  Matrix6 A;
  A.noalias() = J * J.transpose();
  ok_ = A.allFinite() && eig_.Compute(A);
  if (!ok_) {
    eig_.Reset();
    W_.setZero();
    sigma_min_ = 0.0;
    damped_ = true;
    return false;
  }
  const Vector6& mu = eig_.eigenvalues();
  Vector6 w;
  sigma_min_ = INFINITY;
  damped_ = false;
  for (int i = 0; i < 6; ++i) {
    const double s2 = std::max(0.0, mu[i]);
    const double s = std::sqrt(s2);
    sigma_min_ = std::min(sigma_min_, s);
    double l2 = 0.0;
    if (s < epsilon) {  // damping that vanishes continuously at sigma = epsilon
      const double r = s / epsilon;
      l2 = lambda_max * lambda_max * (1.0 - r * r);
      damped_ = true;
    }
    const double d = s2 + l2;
    w[i] = d > 0.0 ? 1.0 / d : 0.0;
  }
  const Matrix6& U = eig_.eigenvectors();
  W_.noalias() = U * w.asDiagonal() * U.transpose();
  return true;
}

void DampedPseudoInverse::Solve(const Eigen::Ref<const Matrix6X>& J, const Vector6& x,
                                RefVectorX dq) const {
  if (!ok_) {
    dq.setZero();
    return;
  }
  const Vector6 y = W_ * x;
  dq.noalias() = J.transpose() * y;
}

}  // namespace orbitank
