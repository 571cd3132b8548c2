// Task model of the law (36) under P.4 (base treated as fixed); see fixed_base_law.hpp.
#include "orbitank/control/fixed_base_law.hpp"

namespace orbitank {

void FixedBaseLaw::TaskModel(const Model& /*model*/, Data& data, const Matrix6X& J_full,
                             const VectorX& b_theta, MatrixX& M, Matrix6X& J) const {
  // P.4 (29)/(30): base treated as fixed -> arm block of M plus (I+K_T)^-1 B (13).
  const int n = static_cast<int>(b_theta.size());
  M = data.M.bottomRightCorner(n, n);
  M.diagonal() += b_theta;
  J = J_full.rightCols(n);
}

void FixedBaseLaw::BiasDrift(const Data& /*data*/, const VectorX& b, const Matrix6X& /*J_full*/,
                             const Matrix6X& JMinv, VectorX& /*tmp_n*/, Vector6& xdd0) const {
  // Held or fixed base: x_dd0 = -J_m (M + B_theta)^-1 C q_dot + J_dot q_dot (20)
  xdd0.noalias() = -(JMinv * b.tail(JMinv.cols()));
}

}  // namespace orbitank
