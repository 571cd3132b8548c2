#include "orbitank/control/nullspace.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/control/smooth_step.hpp"

namespace orbitank {

void ComputeNullspaceProjector(const Eigen::Ref<const Matrix6X>& J, const Eigen::Ref<const Matrix6X>& JMinv,
                               const Matrix6& Lambda, Eigen::Ref<MatrixX> N, Matrix6X& scratch) {
  // (23) N = I - J^T Lambda_sigma J M_sigma^-1. Coefficient-based products: for 6 x 7 operands
  // Eigen's blocked GEMM path costs more than the arithmetic.
  scratch.noalias() = Lambda.lazyProduct(JMinv);  // Lambda J M^-1 (6 x n)
  N.noalias() = -J.transpose().lazyProduct(scratch);
  N.diagonal().array() += 1.0;
}

NullspaceTask::NullspaceTask(int n, const NullspaceParams& params) : params_(params) {
  params.Validate(ParamPath("null space"), {n});
  fixed_posture_ = params.q_n.size() == n;
  q_n_ = fixed_posture_ ? params.q_n : VectorX::Zero(n);
}

void NullspaceTask::Reset(ConstRefVectorX q_now) {
  if (!fixed_posture_) q_n_ = q_now;
}

void NullspaceTask::Compute(ConstRefVectorX q, ConstRefVectorX dq, RefVectorX tau_n) const {
  tau_n = params_.stiffness * (q_n_ - q) - params_.damping * dq;  // (14)
}

bool NullspaceTask::Retarget(double stiffness, double damping, double ramp_time) {
  if (!(std::isfinite(stiffness) && stiffness >= 0.0 && std::isfinite(damping) && damping >= 0.0))
    return false;
  from_k_ = params_.stiffness;  // a ramp still running continues from where it is
  from_d_ = params_.damping;
  to_k_ = stiffness;
  to_d_ = damping;
  ramp_time_ = ramp_time;
  progress_ = 0.0;
  Advance(0.0);
  return true;
}

void NullspaceTask::Advance(double dt) {
  if (progress_ >= 1.0) return;
  progress_ = ramp_time_ > 0.0 ? progress_ + dt / ramp_time_ : 1.0;
  if (progress_ > 1.0 - 1e-9) progress_ = 1.0;  // the sum of ticks may miss 1 by rounding
  const double s = SmoothStep(progress_);
  params_.stiffness = (1.0 - s) * from_k_ + s * to_k_;
  params_.damping = (1.0 - s) * from_d_ + s * to_d_;
}

}  // namespace orbitank
