// Forward dynamics, eq. (2) solved for the acceleration. Two implementations:
//  - ForwardDynamicsAba (aba.cpp): the articulated-body algorithm, O(n);
//  - ForwardDynamicsCrba (here): CRBA + RNEA bias + a tree-sparse L^T D L factorization of M_s
//    (Featherstone, RBDA Table 6.3; the factor has the sparsity of the kinematic tree).
// Measured on the built-in robot (nv = 13, docs/benchmarks.md) ABA is ~1.4x faster, so
// ForwardDynamics uses ABA.
#include "orbitank/dynamics/algorithms.hpp"
#include "detail.hpp"

namespace orbitank {
namespace {

/// In place: H (lower triangle used) := L^T D L factor, D on the diagonal, L below it
/// (unit diagonal implied), using the dof tree lambda (lambda[k] < k).
void FactorLtdl(MatrixX& H, const std::vector<int>& lambda) {
  const int n = static_cast<int>(H.rows());
  for (int k = n - 1; k >= 0; --k) {
    const double inv_hkk = 1.0 / H(k, k);
    for (int i = lambda[static_cast<std::size_t>(k)]; i >= 0; i = lambda[static_cast<std::size_t>(i)]) {
      const double a = H(k, i) * inv_hkk;
      for (int j = i; j >= 0; j = lambda[static_cast<std::size_t>(j)]) H(i, j) -= a * H(k, j);
      H(k, i) = a;
    }
  }
}

/// Solves (L^T D L) x = b in place (x overwrites b).
void SolveLtdl(const MatrixX& H, const std::vector<int>& lambda, RefVectorX x) {
  const int n = static_cast<int>(H.rows());
  // L^T y = b
  for (int i = n - 1; i >= 0; --i) {
    for (int j = lambda[static_cast<std::size_t>(i)]; j >= 0; j = lambda[static_cast<std::size_t>(j)]) {
      x[j] -= H(i, j) * x[i];
    }
  }
  // D z = y
  for (int i = 0; i < n; ++i) x[i] /= H(i, i);
  // L x = z
  for (int i = 0; i < n; ++i) {
    for (int j = lambda[static_cast<std::size_t>(i)]; j >= 0; j = lambda[static_cast<std::size_t>(j)]) {
      x[i] -= H(i, j) * x[j];
    }
  }
}

}  // namespace

const VectorX& ForwardDynamics(const Model& model, Data& data, ConstRefVectorX q,
                               ConstRefVectorX v, ConstRefVectorX tau) {
  return ForwardDynamicsAba(model, data, q, v, tau);
}

const VectorX& ForwardDynamicsCrba(const Model& model, Data& data, ConstRefVectorX q,
                                   ConstRefVectorX v, ConstRefVectorX tau) {
  detail::ComputePlacements(model, data, q);
  detail::CrbaPass(model, data);
  detail::RneaPass(model, data, v, nullptr, true, data.nle);
  data.v_last = v;
  // M_s ddq = tau - (C_s v + g), eq. (2)
  data.tmp_nvnv = data.M;
  FactorLtdl(data.tmp_nvnv, data.dof_parent);
  data.ddq = tau - data.nle;
  SolveLtdl(data.tmp_nvnv, data.dof_parent, data.ddq);
  return data.ddq;
}

}  // namespace orbitank
