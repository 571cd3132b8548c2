// Task model of the floating-base law (27); see floating_base_law.hpp.
#include "orbitank/control/floating_base_law.hpp"

#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {

void FloatingBaseLaw::TaskModel(const Model& model, Data& data, const Matrix6X& J_full,
                                const VectorX& b_theta, MatrixX& M, Matrix6X& J) const {
  // (22) M_sigma with the shaped motor inertia, generalized Jacobian (zero momentum); (24) is
  // formed by the controller with the singularity floor, so the reduction skips Lambda_sigma.
  ComputeReducedDynamics(model, data, J_full, b_theta, /*compute_lambda=*/false);
  M = data.M_sigma;
  J = data.J_gen;
}

void FloatingBaseLaw::BiasDrift(const Data& data, const VectorX& b, const Matrix6X& J_full,
                                const Matrix6X& JMinv, VectorX& tmp_n, Vector6& xdd0) const {
  // Block inverse of M' = [M_b M_c; M_c^T M + B_theta] (22):
  // J (M')^-1 = [J_b M_b^-1 - J_gen M_sigma^-1 M_c^T M_b^-1,  J_gen M_sigma^-1].
  Vector6 y = b.head<6>();
  data.llt_Mb.solveInPlace(y);  // M_b^-1 b_b
  tmp_n = b.tail(JMinv.cols());
  tmp_n.noalias() -= data.Mbinv_Mc.transpose() * b.head<6>();  // b_m - M_c^T M_b^-1 b_b
  xdd0.noalias() = -(J_full.leftCols<6>() * y);
  xdd0.noalias() -= JMinv * tmp_n;
}

}  // namespace orbitank
