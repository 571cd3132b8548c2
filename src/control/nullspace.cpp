#include "orbitank/control/nullspace.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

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

}  // namespace orbitank
