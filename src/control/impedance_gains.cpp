#include "orbitank/control/impedance_gains.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"

namespace orbitank {

bool IsSpd(const Matrix6& A) {
  if (!A.allFinite()) return false;
  if (!A.isApprox(A.transpose(), 1e-9)) return false;
  Eigen::LLT<Matrix6> llt(A);
  return llt.info() == Eigen::Success;
}

bool DoubleDiagonalize(const Matrix6& Lambda, const Matrix6& K, Matrix6* Q, Vector6* k_w) {
  // L = chol(Lambda); A = L^-1 K L^-T = U diag(k_w^2) U^T; Q = U^T L^T.
  Eigen::LLT<Matrix6> llt(Lambda);
  if (llt.info() != Eigen::Success) return false;
  const Matrix6 L = llt.matrixL();
  Matrix6 A = K;
  llt.matrixL().solveInPlace(A);                                   // L^-1 K
  A.transposeInPlace();                                            // K L^-T (K symmetric)
  llt.matrixL().solveInPlace(A);                                   // L^-1 K L^-T
  A = 0.5 * (A + A.transpose()).eval();
  Eigen::SelfAdjointEigenSolver<Matrix6> es(A);
  if (es.info() != Eigen::Success || es.eigenvalues().minCoeff() <= 0.0) return false;
  *Q = es.eigenvectors().transpose() * L.transpose();
  *k_w = es.eigenvalues().cwiseSqrt();
  return true;
}

bool SymmetricSqrtAndInverse(const Matrix6& A, double floor, Matrix6* sqrt_A, Matrix6* inv_A) {
  Eigen::SelfAdjointEigenSolver<Matrix6> es(0.5 * (A + A.transpose()));
  Vector6 ev = es.eigenvalues();
  const bool clamped = ev.minCoeff() < floor;
  ev = ev.cwiseMax(floor);
  const Matrix6& V = es.eigenvectors();
  if (sqrt_A) *sqrt_A = V * ev.cwiseSqrt().asDiagonal() * V.transpose();
  if (inv_A) *inv_A = V * ev.cwiseInverse().asDiagonal() * V.transpose();
  return clamped;
}

ImpedanceGainScheduler::ImpedanceGainScheduler(const ImpedanceGainParams& p) : params_(p) {
  p.Validate(ParamPath("impedance gains"));
  gains_.K_c = p.stiffness.asDiagonal();
  K_c_const_ = p.k_const_scale * gains_.K_c;
}

bool ImpedanceGainScheduler::Activate(const Matrix6& Lambda0) {
  if (!IsSpd(Lambda0)) return false;
  Matrix6 L0_sqrt, L0_inv;
  SymmetricSqrtAndInverse(Lambda0, 0.0, &L0_sqrt, &L0_inv);
  const Matrix6 K_d = params_.stiffness.asDiagonal();
  switch (params_.mode) {
    case ImpedanceGainMode::kNominal: {
      Matrix6 Q0;
      if (!DoubleDiagonalize(Lambda0, K_d, &Q0, &K_w_)) return false;
      // R = Q0 Lambda0^-1/2 is orthogonal (Q0^T Q0 = Lambda0).
      Matrix6 inv_sqrt;
      SymmetricSqrtAndInverse(L0_sqrt, 0.0, nullptr, &inv_sqrt);
      R_ = Q0 * inv_sqrt;
      break;
    }
    case ImpedanceGainMode::kConstant:
      R_.setIdentity();
      break;
    case ImpedanceGainMode::kLiteral:
      R_.setIdentity();
      K_w_ = params_.stiffness.cwiseSqrt();
      break;
  }
  Update(Lambda0, L0_sqrt);
  if (params_.mode == ImpedanceGainMode::kConstant) {
    K_c_const_ = K_d;
  } else if (params_.use_explicit_K_const) {
    K_c_const_ = params_.K_const;
  } else {
    K_c_const_ = params_.k_const_scale * gains_.K_c;
  }
  return true;
}

const ImpedanceGains& ImpedanceGainScheduler::Update(const Matrix6& Lambda, const Matrix6& Lambda_sqrt) {
  const Vector6& xi = params_.damping_ratio;
  switch (params_.mode) {
    case ImpedanceGainMode::kNominal:
    case ImpedanceGainMode::kLiteral: {
      // Q = R Lambda^1/2, P = Q^T: Lambda = P Q (7)
      gains_.Q.noalias() = R_ * Lambda_sqrt;
      gains_.P = gains_.Q.transpose();
      gains_.K_w = K_w_;
      break;
    }
    case ImpedanceGainMode::kConstant: {
      Matrix6 Q;
      Vector6 k_w;
      const Matrix6 K_d = params_.stiffness.asDiagonal();
      if (DoubleDiagonalize(Lambda, K_d, &Q, &k_w)) {
        gains_.Q = Q;
        gains_.P = Q.transpose();
        gains_.K_w = k_w;
      }
      break;
    }
  }
  // (7): K_c = P K_w^2 Q, D_c = 2 P D_xi K_w Q
  const Vector6 kw2 = gains_.K_w.cwiseAbs2();
  gains_.K_c.noalias() = gains_.P * kw2.asDiagonal() * gains_.Q;
  gains_.D_c.noalias() = gains_.P * (2.0 * xi.cwiseProduct(gains_.K_w)).asDiagonal() * gains_.Q;
  gains_.K_c = 0.5 * (gains_.K_c + gains_.K_c.transpose()).eval();
  gains_.D_c = 0.5 * (gains_.D_c + gains_.D_c.transpose()).eval();
  return gains_;
}

}  // namespace orbitank
