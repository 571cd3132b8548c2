#include "orbitank/common/jacobi_eigen.hpp"

#include <cmath>

namespace orbitank {

namespace {

// Modified Gram-Schmidt on the columns: keeps the warm start orthonormal to machine precision.
bool Orthonormalize(Matrix6& V) {
  for (int j = 0; j < 6; ++j) {
    for (int i = 0; i < j; ++i) V.col(j) -= V.col(i).dot(V.col(j)) * V.col(i);
    const double n = V.col(j).norm();
    if (!(n > 1e-6)) return false;
    V.col(j) /= n;
  }
  return true;
}

}  // namespace

void JacobiEigen6::Reset() {
  V_.setIdentity();
  sweeps_ = 0;
}

bool JacobiEigen6::Compute(const Matrix6& A) {
  if (!A.allFinite()) return false;
  if (!Orthonormalize(V_)) V_.setIdentity();
  const Matrix6 S = 0.5 * (A + A.transpose());
  B_.noalias() = V_.transpose() * S;
  const Matrix6 T = B_ * V_;
  B_ = 0.5 * (T + T.transpose());
  // An off-diagonal entry is negligible at rounding level relative to its diagonal pair (keeps
  // the relative accuracy of small eigenvalues of SPD matrices, Demmel & Veselic) or to the norm.
  const double abs_floor2 = 1e-32 * S.squaredNorm();
  sweeps_ = 0;
  for (int rotations = 1; rotations > 0;) {
    if (++sweeps_ > kMaxSweeps) {
      V_.setIdentity();
      return false;
    }
    rotations = 0;
    for (int p = 0; p < 5; ++p) {
      for (int q = p + 1; q < 6; ++q) {
        const double bpq = B_(p, q);
        // |b_pq| <= 1e-16 sqrt(|b_pp b_qq|) or <= 1e-16 |S|, compared squared (no sqrt).
        const double bpq2 = bpq * bpq;
        if (bpq2 <= 1e-32 * std::abs(B_(p, p) * B_(q, q)) || bpq2 <= abs_floor2) continue;
        ++rotations;
        // Symmetric Schur 2x2 (Golub & Van Loan 8.5.2): B <- J^T B J zeroes B(p, q).
        const double tau = (B_(q, q) - B_(p, p)) / (2.0 * bpq);
        const double at = std::abs(tau);
        double t, c;
        if (at > 1e4) {
          // Nearly diagonal pair (the warm-started case): sqrt(1 + tau^2) = |tau| + 1/(2|tau|)
          // and 1/sqrt(1 + t^2) = 1 - t^2/2 to O(tau^-4) < 1e-16, one division instead of
          // two square roots and two divisions.
          t = 1.0 / (2.0 * at + 0.5 / at);
          c = 1.0 - 0.5 * t * t;
        } else {
          t = 1.0 / (at + std::sqrt(1.0 + tau * tau));
          c = 1.0 / std::sqrt(1.0 + t * t);
        }
        if (tau < 0.0) t = -t;
        const double s = t * c;
        // Columns p, q of B J (contiguous, vectorized); rows k != p, q of the result are these,
        // the 2x2 block has the closed form, and rows p, q follow by symmetry.
        const Vector6 bp = B_.col(p), bq = B_.col(q);
        B_.col(p) = c * bp - s * bq;
        B_.col(q) = s * bp + c * bq;
        B_(p, p) = bp(p) - t * bpq;
        B_(q, q) = bq(q) + t * bpq;
        B_(p, q) = B_(q, p) = 0.0;
        B_.row(p) = B_.col(p).transpose();
        B_.row(q) = B_.col(q).transpose();
        const Vector6 vp = V_.col(p), vq = V_.col(q);  // V <- V J
        V_.col(p) = c * vp - s * vq;
        V_.col(q) = s * vp + c * vq;
      }
    }
  }
  mu_ = B_.diagonal();
  return mu_.allFinite();
}

}  // namespace orbitank
