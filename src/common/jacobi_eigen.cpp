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
  const double abs_floor = 1e-16 * S.norm();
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
        if (std::abs(bpq) <= 1e-16 * std::sqrt(std::abs(B_(p, p) * B_(q, q))) + abs_floor) continue;
        ++rotations;
        // Symmetric Schur 2x2 (Golub & Van Loan 8.5.2): zero B(p, q).
        const double tau = (B_(q, q) - B_(p, p)) / (2.0 * bpq);
        const double t = (tau >= 0.0 ? 1.0 : -1.0) / (std::abs(tau) + std::sqrt(1.0 + tau * tau));
        const double c = 1.0 / std::sqrt(1.0 + t * t), s = t * c;
        for (int k = 0; k < 6; ++k) {  // B <- B J (columns p, q)
          const double bkp = B_(k, p), bkq = B_(k, q);
          B_(k, p) = c * bkp - s * bkq;
          B_(k, q) = s * bkp + c * bkq;
        }
        for (int k = 0; k < 6; ++k) {  // B <- J^T B (rows p, q)
          const double bpk = B_(p, k), bqk = B_(q, k);
          B_(p, k) = c * bpk - s * bqk;
          B_(q, k) = s * bpk + c * bqk;
        }
        B_(p, q) = B_(q, p) = 0.0;
        for (int k = 0; k < 6; ++k) {  // V <- V J
          const double vkp = V_(k, p), vkq = V_(k, q);
          V_(k, p) = c * vkp - s * vkq;
          V_(k, q) = s * vkp + c * vkq;
        }
      }
    }
  }
  mu_ = B_.diagonal();
  return mu_.allFinite();
}

}  // namespace orbitank
