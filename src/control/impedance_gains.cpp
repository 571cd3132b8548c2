#include "orbitank/control/impedance_gains.hpp"

#include <cmath>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"
#include "orbitank/control/smooth_step.hpp"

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
  to_gains_ = from_gains_ = gains_;
  to_.stiffness = from_.stiffness = p.stiffness;
  to_.xi = from_.xi = p.damping_ratio;
}

bool ImpedanceGainScheduler::ShapeAt(const Vector6& stiffness, const Vector6& xi,
                                     const Matrix6& Lambda, const Matrix6& Lambda_sqrt,
                                     Shape* out) const {
  Shape g;
  g.stiffness = stiffness;
  g.xi = xi;
  switch (params_.mode) {
    case ImpedanceGainMode::kNominal: {
      // K_d = Q^T K_w^2 Q at this Lambda; R = Q Lambda^-1/2 is orthogonal (Q^T Q = Lambda).
      Matrix6 Q;
      if (!DoubleDiagonalize(Lambda, stiffness.asDiagonal(), &Q, &g.K_w)) return false;
      Matrix6 inv_sqrt;
      SymmetricSqrtAndInverse(Lambda_sqrt, 0.0, nullptr, &inv_sqrt);
      g.R = Q * inv_sqrt;
      break;
    }
    case ImpedanceGainMode::kConstant:
      break;  // K_d itself; Q follows Lambda(q) at every update
    case ImpedanceGainMode::kLiteral:
      g.K_w = stiffness.cwiseSqrt();
      break;
  }
  *out = g;
  return true;
}

bool ImpedanceGainScheduler::Activate(const Matrix6& Lambda0) {
  if (!IsSpd(Lambda0)) return false;
  Matrix6 L0_sqrt, L0_inv;
  SymmetricSqrtAndInverse(Lambda0, 0.0, &L0_sqrt, &L0_inv);
  if (!ShapeAt(params_.stiffness, params_.damping_ratio, Lambda0, L0_sqrt, &to_)) return false;
  from_ = to_;
  progress_ = 1.0;
  Update(Lambda0, L0_sqrt);
  if (params_.mode == ImpedanceGainMode::kConstant) {
    K_c_const_ = params_.stiffness.asDiagonal();
  } else if (params_.use_explicit_K_const) {
    K_c_const_ = params_.K_const;
  } else {
    K_c_const_ = params_.k_const_scale * gains_.K_c;
  }
  return true;
}

bool ImpedanceGainScheduler::Retarget(const Vector6& stiffness, const Vector6& damping_ratio,
                                      const Matrix6& Lambda, const Matrix6& Lambda_sqrt,
                                      double ramp_time) {
  if (!stiffness.allFinite() || (stiffness.array() <= 0.0).any()) return false;
  if (!damping_ratio.allFinite() || (damping_ratio.array() <= 0.0).any()) return false;
  if (!IsSpd(Lambda)) return false;
  Shape next;
  if (!ShapeAt(stiffness, damping_ratio, Lambda, Lambda_sqrt, &next)) return false;
  from_ = to_;  // a ramp still running ends at its target
  from_gains_ = to_gains_;
  to_ = next;
  params_.stiffness = stiffness;  // a later re-activation keeps the new values
  params_.damping_ratio = damping_ratio;
  ramp_time_ = ramp_time;
  progress_ = ramp_time > 0.0 ? 0.0 : 1.0;
  return true;
}

void ImpedanceGainScheduler::Advance(double dt) {
  if (progress_ >= 1.0) return;
  progress_ += dt / ramp_time_;
  if (progress_ > 1.0 - 1e-9) progress_ = 1.0;  // the sum of ticks may miss 1 by rounding
  Blend();
}

void ImpedanceGainScheduler::Blend() {
  // Online change: convex blend of the old and the new gains, per tick (the model-rate steps
  // of a blend held between updates would pass (1 + K_T) times into u, docs/scenarios.md#events).
  gains_ = to_gains_;
  if (progress_ >= 1.0) return;
  const double s = SmoothStep(progress_);
  gains_.K_c = (1.0 - s) * from_gains_.K_c + s * to_gains_.K_c;
  gains_.D_c = (1.0 - s) * from_gains_.D_c + s * to_gains_.D_c;
}

void ImpedanceGainScheduler::Compose(const Shape& shape, const Matrix6& Lambda,
                                     const Matrix6& Lambda_sqrt, ImpedanceGains* g) const {
  switch (params_.mode) {
    case ImpedanceGainMode::kNominal:
    case ImpedanceGainMode::kLiteral: {
      // Q = R Lambda^1/2, P = Q^T: Lambda = P Q (7)
      g->Q.noalias() = shape.R * Lambda_sqrt;
      g->P = g->Q.transpose();
      g->K_w = shape.K_w;
      break;
    }
    case ImpedanceGainMode::kConstant: {
      Matrix6 Q;
      Vector6 k_w;
      if (DoubleDiagonalize(Lambda, shape.stiffness.asDiagonal(), &Q, &k_w)) {
        g->Q = Q;
        g->P = Q.transpose();
        g->K_w = k_w;
      }
      break;
    }
  }
  // (7): K_c = P K_w^2 Q, D_c = 2 P D_xi K_w Q
  const Vector6 kw2 = g->K_w.cwiseAbs2();
  g->K_c.noalias() = g->P * kw2.asDiagonal() * g->Q;
  g->D_c.noalias() = g->P * (2.0 * shape.xi.cwiseProduct(g->K_w)).asDiagonal() * g->Q;
  g->K_c = 0.5 * (g->K_c + g->K_c.transpose()).eval();
  g->D_c = 0.5 * (g->D_c + g->D_c.transpose()).eval();
}

const ImpedanceGains& ImpedanceGainScheduler::Update(const Matrix6& Lambda,
                                                     const Matrix6& Lambda_sqrt) {
  Compose(to_, Lambda, Lambda_sqrt, &to_gains_);
  if (progress_ < 1.0) Compose(from_, Lambda, Lambda_sqrt, &from_gains_);
  Blend();
  return gains_;
}

}  // namespace orbitank
