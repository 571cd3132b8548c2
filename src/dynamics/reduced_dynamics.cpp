// Zero-momentum reduced dynamics of the free-floating arm, eqs. (21)-(24):
//   M_sigma = (M + extra) - M_c^T M_b^-1 M_c                       (22), extra = (I + K_T)^-1 B of (13)
//   J_gen   = J_m - J_b M_b^-1 M_c   (generalized Jacobian: x_dot = J_gen q_dot when H = 0, P.4)
//   Lambda_sigma = (J_gen M_sigma^-1 J_gen^T)^-1                  (24)
// Interpretation of J in (23)/(24) as the generalized Jacobian: docs/interpretation.md.
#include "orbitank/dynamics/algorithms.hpp"
#include "detail.hpp"

namespace orbitank {

void ComputeReducedDynamics(const Model& model, Data& data, int frame,
                            ConstRefVectorX extra_joint_inertia, bool compute_lambda) {
  FrameJacobian(model, data, frame, ReferenceFrame::kWorld, data.J_scratch);
  ComputeReducedDynamics(model, data, data.J_scratch, extra_joint_inertia, compute_lambda);
}

void ComputeReducedDynamics(const Model& model, Data& data, const Matrix6X& J_world,
                            ConstRefVectorX extra_joint_inertia, bool compute_lambda) {
  const int n = model.njoints;
  if (!model.floating()) {
    // Fixed base: no base block; M_sigma = M + extra, J_gen = J.
    data.M_sigma = data.M;
    if (extra_joint_inertia.size() == n) data.M_sigma.diagonal() += extra_joint_inertia;
    data.J_gen = J_world;
  } else {
    const auto Mb = data.M.topLeftCorner<6, 6>();
    const auto Mc = data.M.topRightCorner(6, n);
    // M_b is the (SPD) inertia of the whole system about the base origin: Cholesky is safe.
    data.llt_Mb.compute(Mb);
    data.Mbinv_Mc = Mc;
    data.llt_Mb.solveInPlace(data.Mbinv_Mc);
    // (22)
    data.M_sigma = data.M.bottomRightCorner(n, n);
    data.M_sigma.noalias() -= Mc.transpose().lazyProduct(data.Mbinv_Mc);  // small: no GEMM blocking
    if (extra_joint_inertia.size() == n) data.M_sigma.diagonal() += extra_joint_inertia;
    // Generalized Jacobian, world-aligned: J_gen = J_m - J_b M_b^-1 M_c.
    data.J_gen = J_world.rightCols(n);
    data.J_gen.noalias() -= J_world.leftCols<6>() * data.Mbinv_Mc;
  }
  if (!compute_lambda) return;
  // (24): with M_sigma = L L^T and Y = L^-1 J_gen^T, J_gen M_sigma^-1 J_gen^T = Y^T Y (exactly
  // symmetric, PSD). Its inverse by a pivoted LDLT (robust near, not at, singular poses).
  data.llt_sigma.compute(data.M_sigma);
  data.Y_n6 = data.J_gen.transpose();
  data.llt_sigma.matrixL().solveInPlace(data.Y_n6);
  Matrix6 A;
  A.noalias() = data.Y_n6.transpose() * data.Y_n6;
  data.ldlt_lambda.compute(A);
  data.Lambda_sigma = data.ldlt_lambda.solve(Matrix6::Identity());
  const Matrix6 sym = 0.5 * (data.Lambda_sigma + data.Lambda_sigma.transpose());
  data.Lambda_sigma = sym;
}

}  // namespace orbitank
