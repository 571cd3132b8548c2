// Recursive Newton-Euler: inverse dynamics M a + C v + g and the bias C v + g
// (Featherstone, RBDA Table 5.1), in body coordinates.
#include "detail.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/spatial/motion.hpp"

namespace orbitank {
namespace detail {
namespace {

// f = I a + v x* (I v) of body k, into data.F_B[k].
void BodyForce(Data& data, std::size_t k) {
  const spatial::Inertia& I = data.body_inertia[k];
  const Vector6& V = data.V_B[k];
  const Vector6& A = data.A_B[k];
  Vector3 hl;
  Vector3 ha;
  I.Apply(V.head<3>(), V.tail<3>(), hl, ha);
  Vector3 fl;
  Vector3 fa;
  I.Apply(A.head<3>(), A.tail<3>(), fl, fa);
  const Vector3 w = V.tail<3>();
  // (v, w) x* (hl, ha) = (w x hl, w x ha + v x hl)
  fl += w.cross(hl);
  fa += w.cross(ha) + V.head<3>().cross(hl);
  data.F_B[k].head<3>() = fl;
  data.F_B[k].tail<3>() = fa;
}

// Backward sweep: joint force = S^T f, then pass f to the parent.
void BackwardSweep(const Model& model, Data& data, RefVectorX out) {
  const bool floating = model.floating();
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const auto k = static_cast<std::size_t>(i);
    const auto kp = static_cast<std::size_t>(model.parent[k]);
    const Vector6& F = data.F_B[k];
    out[model.idx_v[k]] = model.joint_type[k] == JointType::kRevolute
                              ? model.axis[k].dot(F.tail<3>())
                              : model.axis[k].dot(F.head<3>());
    if (kp == 0 && !floating) continue;
    Vector3 fl = data.F_B[kp].head<3>();
    Vector3 fa = data.F_B[kp].tail<3>();
    spatial::AddForceToParent(data.X_PB[k], F.head<3>(), F.tail<3>(), fl, fa);
    data.F_B[kp].head<3>() = fl;
    data.F_B[kp].tail<3>() = fa;
  }
}

}  // namespace

void RneaPass(const Model& model, Data& data, ConstRefVectorX v, const double* a, bool with_gravity,
              RefVectorX out) {
  const int nb = model.nbodies;
  const bool floating = model.floating();
  // Base: twist v[0:6] (floating) or 0; acceleration a[0:6] minus gravity in base axes
  // (gravity enters as a fictitious upward acceleration of the root).
  Vector6& V0 = data.V_B[0];
  Vector6& A0 = data.A_B[0];
  if (floating) {
    V0 = v.head<6>();
    if (a != nullptr) {
      A0 = Eigen::Map<const Vector6>(a);
    } else {
      A0.setZero();
    }
  } else {
    V0.setZero();
    A0.setZero();
  }
  if (with_gravity) A0.head<3>().noalias() -= data.X_PB[0].R.transpose() * model.gravity;

  if (floating) BodyForce(data, 0);
  for (int i = 1; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto kp = static_cast<std::size_t>(model.parent[k]);
    const Pose& X = data.X_PB[k];
    const int idx = model.idx_v[k];
    const double qd = v[idx];
    const double qdd = a != nullptr ? a[idx] : 0.0;
    const Vector3& ax = model.axis[k];
    Vector3 vl;
    Vector3 vw;
    spatial::MotionToChild(X, data.V_B[kp].head<3>(), data.V_B[kp].tail<3>(), vl, vw);
    Vector3 al;
    Vector3 aw;
    spatial::MotionToChild(X, data.A_B[kp].head<3>(), data.A_B[kp].tail<3>(), al, aw);
    const Vector3 s = qd * ax;
    if (model.joint_type[k] == JointType::kRevolute) {
      vw += s;
      // a += S qdd + v x (S qd), (v, w) x (0, s) = (v x s, w x s)
      al += vl.cross(s);
      aw += vw.cross(s) + qdd * ax;
    } else {
      vl += s;
      // (v, w) x (s, 0) = (w x s, 0)
      al += vw.cross(s) + qdd * ax;
    }
    data.V_B[k].head<3>() = vl;
    data.V_B[k].tail<3>() = vw;
    data.A_B[k].head<3>() = al;
    data.A_B[k].tail<3>() = aw;
    BodyForce(data, k);
  }
  BackwardSweep(model, data, out);
  if (floating) out.head<6>() = data.F_B[0];
}

}  // namespace detail

const VectorX& NonLinearEffects(const Model& model, Data& data, ConstRefVectorX q,
                                ConstRefVectorX v) {
  detail::ComputePlacements(model, data, q);
  detail::RneaPass(model, data, v, nullptr, true, data.nle);
  data.v_last = v;
  return data.nle;
}

const VectorX& VelocityProductsAtLastPose(const Model& model, Data& data, ConstRefVectorX v) {
  detail::RneaPass(model, data, v, nullptr, false, data.nle);
  data.v_last = v;
  return data.nle;
}

const VectorX& Rnea(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v,
                    ConstRefVectorX a) {
  detail::ComputePlacements(model, data, q);
  detail::RneaPass(model, data, v, a.data(), true, data.tau);
  data.v_last = v;
  return data.tau;
}

}  // namespace orbitank
