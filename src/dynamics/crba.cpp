// Joint-space mass matrix M_s of eq. (4) by the composite-rigid-body algorithm
// (Featherstone, RBDA Table 6.2), in body coordinates with 10-number inertias.
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/spatial/motion.hpp"
#include "detail.hpp"

namespace orbitank {
namespace detail {

void CrbaPass(const Model& model, Data& data) {
  const int nb = model.nbodies;
  const bool floating = model.floating();
  MatrixX& M = data.M;
  M.setZero();  // entries of non-ancestor pairs (branches) stay zero
  for (int i = 0; i < nb; ++i) data.I_C[static_cast<std::size_t>(i)] = data.body_inertia[static_cast<std::size_t>(i)];
  // Backward sweep: when body i is reached, its composite inertia is complete.
  for (int i = nb - 1; i >= 1; --i) {
    const auto k = static_cast<std::size_t>(i);
    const spatial::Inertia& Ic = data.I_C[k];
    const Vector3& a = model.axis[k];
    // F = I_c S: revolute S = (0, a) -> (-h x a, I a); prismatic S = (a, 0) -> (m a, h x a).
    Vector3 f;
    Vector3 n;
    const bool revolute = model.joint_type[k] == JointType::kRevolute;
    if (revolute) {
      f = a.cross(Ic.h);
      n.noalias() = Ic.I * a;
    } else {
      f = Ic.m * a;
      n = Ic.h.cross(a);
    }
    const int ci = model.idx_v[k];
    M(ci, ci) = revolute ? a.dot(n) : a.dot(f);
    // Carry F up the path: M(j, i) = S_j^T ^jX_i^* F.
    int j = i;
    while (true) {
      const auto kj = static_cast<std::size_t>(j);
      const int p = model.parent[kj];
      Vector3 fp;
      Vector3 np;
      spatial::ForceToParent(data.X_PB[kj], f, n, fp, np);
      f = fp;
      n = np;
      if (p == 0) {
        if (floating) {
          M.block<3, 1>(0, ci) = f;
          M.block<3, 1>(3, ci) = n;
          M.block<1, 3>(ci, 0) = f.transpose();
          M.block<1, 3>(ci, 3) = n.transpose();
        }
        break;
      }
      const auto kp = static_cast<std::size_t>(p);
      const int cj = model.idx_v[kp];
      const double mji = model.joint_type[kp] == JointType::kRevolute ? model.axis[kp].dot(n)
                                                                       : model.axis[kp].dot(f);
      M(cj, ci) = mji;
      M(ci, cj) = mji;
      j = p;
    }
    Ic.AddToParent(data.X_PB[k], data.I_C[static_cast<std::size_t>(model.parent[k])]);
  }
  if (floating) M.topLeftCorner<6, 6>() = data.I_C[0].ToMatrix();
}

}  // namespace detail

const MatrixX& Crba(const Model& model, Data& data, ConstRefVectorX q) {
  detail::ComputePlacements(model, data, q);
  detail::CrbaPass(model, data);
  return data.M;
}

}  // namespace orbitank
