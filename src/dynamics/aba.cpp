// Forward dynamics by the articulated-body algorithm (Featherstone, RBDA Table 7.1, floating
// base per Sec. 9.2), in body coordinates with 3x3-block articulated inertias. This is what
// ForwardDynamics uses: faster than CRBA + LTDL (ForwardDynamicsCrba) for nv = 13
// (docs/benchmarks.md). Gravity: the uniform field is a fictitious acceleration of every frame,
// so the root is given a_0 = -a_g (fixed base) or the base result is shifted by +a_g (floating).
#include "detail.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/spatial/motion.hpp"

namespace orbitank {
namespace {

Matrix3 Skew(const Vector3& p) {
  Matrix3 P;
  P << 0, -p.z(), p.y(), p.z(), 0, -p.x(), -p.y(), p.x(), 0;
  return P;
}

/// parent += F Ia F^T, F = [[R, 0], [[p]x R, R]] the child->parent force transform.
void AddArticulatedToParent(const Pose& X, const Matrix6& Ia, Matrix6& parent) {
  const Matrix3& R = X.R;
  const Matrix3 P = Skew(X.p);
  Matrix3 tmp;
  tmp.noalias() = R * Ia.topLeftCorner<3, 3>();
  Matrix3 A;
  A.noalias() = tmp * R.transpose();
  tmp.noalias() = R * Ia.topRightCorner<3, 3>();
  Matrix3 B;
  B.noalias() = tmp * R.transpose();
  tmp.noalias() = R * Ia.bottomRightCorner<3, 3>();
  Matrix3 C;
  C.noalias() = tmp * R.transpose();
  // shift: [[1, 0], [P, 1]] [[A, B], [B^T, C]] [[1, -P], [0, 1]]
  Matrix3 AP;
  AP.noalias() = A * P;
  Matrix3 PB;
  PB.noalias() = P * B;
  Matrix3 Bn = B - AP;
  Matrix3 PAP;
  PAP.noalias() = P * AP;
  Matrix3 Cn = C + PB + PB.transpose() - PAP;
  parent.topLeftCorner<3, 3>() += A;
  parent.topRightCorner<3, 3>() += Bn;
  parent.bottomLeftCorner<3, 3>() += Bn.transpose();
  parent.bottomRightCorner<3, 3>() += Cn;
}

/// Pass 1, root to leaves: body velocities V_i, c_i = V_i x S qd, IA_i = I_i,
/// pA_i = V_i x* I_i V_i.
void AbaVelocityPass(const Model& model, Data& data, ConstRefVectorX v) {
  std::vector<Matrix6>& IA = data.U_tmp;  // articulated inertias
  std::vector<Vector6>& pA = data.F_B;    // bias forces
  std::vector<Vector6>& c = data.A_B;     // velocity-product accelerations
  data.V_B[0] = model.floating() ? Vector6(v.head<6>()) : Vector6::Zero();
  for (int i = 0; i < model.nbodies; ++i) {
    const auto k = static_cast<std::size_t>(i);
    if (i > 0) {
      const auto kp = static_cast<std::size_t>(model.parent[k]);
      Vector3 vl;
      Vector3 vw;
      spatial::MotionToChild(data.X_PB[k], data.V_B[kp].head<3>(), data.V_B[kp].tail<3>(), vl, vw);
      const Vector3 s = v[model.idx_v[k]] * model.axis[k];
      if (model.joint_type[k] == JointType::kRevolute) {
        vw += s;
        c[k].head<3>() = vl.cross(s);
        c[k].tail<3>() = vw.cross(s);
      } else {
        vl += s;
        c[k].head<3>() = vw.cross(s);
        c[k].tail<3>().setZero();
      }
      data.V_B[k].head<3>() = vl;
      data.V_B[k].tail<3>() = vw;
    } else {
      c[k].setZero();
    }
    const spatial::Inertia& I = data.body_inertia[k];
    IA[k] = I.ToMatrix();
    const Vector6& V = data.V_B[k];
    Vector3 hl;
    Vector3 ha;
    I.Apply(V.head<3>(), V.tail<3>(), hl, ha);
    pA[k].head<3>() = V.tail<3>().cross(hl);
    pA[k].tail<3>() = V.tail<3>().cross(ha) + V.head<3>().cross(hl);
  }
}

/// Pass 2, leaves to root: U_i = IA_i S_i, D_i = S_i^T U_i, u_i = tau_i - S_i^T pA_i, and the
/// articulated inertia and bias force each body passes to its parent.
void AbaInertiaPass(const Model& model, Data& data, ConstRefVectorX tau) {
  std::vector<Matrix6>& IA = data.U_tmp;
  std::vector<Vector6>& pA = data.F_B;
  const std::vector<Vector6>& c = data.A_B;
  const bool floating = model.floating();
  for (int i = model.nbodies - 1; i >= 1; --i) {
    const auto k = static_cast<std::size_t>(i);
    const int idx = model.idx_v[k];
    const Vector3& a = model.axis[k];
    const bool revolute = model.joint_type[k] == JointType::kRevolute;
    Vector6 Ui;
    double si_pA;
    if (revolute) {
      Ui.noalias() = IA[k].rightCols<3>() * a;
      si_pA = a.dot(pA[k].tail<3>());
    } else {
      Ui.noalias() = IA[k].leftCols<3>() * a;
      si_pA = a.dot(pA[k].head<3>());
    }
    const double Di = revolute ? a.dot(Ui.tail<3>()) : a.dot(Ui.head<3>());
    const double ui = tau[idx] - si_pA;
    data.aba_U[k] = Ui;
    data.aba_Dinv[idx] = 1.0 / Di;
    data.aba_u[idx] = ui;
    if (model.parent[k] == 0 && !floating) continue;
    const Matrix6 Ia = IA[k] - (Ui / Di) * Ui.transpose();
    const Vector6 pa = pA[k] + Ia * c[k] + Ui * (ui / Di);
    const auto kp = static_cast<std::size_t>(model.parent[k]);
    AddArticulatedToParent(data.X_PB[k], Ia, IA[kp]);
    Vector3 fl = pA[kp].head<3>();
    Vector3 fa = pA[kp].tail<3>();
    spatial::AddForceToParent(data.X_PB[k], pa.head<3>(), pa.tail<3>(), fl, fa);
    pA[kp].head<3>() = fl;
    pA[kp].tail<3>() = fa;
  }
}

/// Pass 3, root to leaves: the joint accelerations from the root's acceleration c_0 (on exit
/// c_i holds the body accelerations).
void AbaAccelerationPass(const Model& model, Data& data) {
  std::vector<Vector6>& c = data.A_B;
  for (int i = 1; i < model.nbodies; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const auto kp = static_cast<std::size_t>(model.parent[k]);
    const int idx = model.idx_v[k];
    Vector3 al;
    Vector3 aw;
    spatial::MotionToChild(data.X_PB[k], c[kp].head<3>(), c[kp].tail<3>(), al, aw);
    al += c[k].head<3>();
    aw += c[k].tail<3>();
    const Vector6& Ui = data.aba_U[k];
    const double qdd =
        (data.aba_u[idx] - (Ui.head<3>().dot(al) + Ui.tail<3>().dot(aw))) * data.aba_Dinv[idx];
    data.ddq[idx] = qdd;
    if (model.joint_type[k] == JointType::kRevolute) {
      aw += qdd * model.axis[k];
    } else {
      al += qdd * model.axis[k];
    }
    c[k].head<3>() = al;
    c[k].tail<3>() = aw;
  }
}

}  // namespace

const VectorX& ForwardDynamicsAba(const Model& model, Data& data, ConstRefVectorX q,
                                  ConstRefVectorX v, ConstRefVectorX tau) {
  detail::ComputePlacements(model, data, q);
  AbaVelocityPass(model, data, v);
  AbaInertiaPass(model, data, tau);
  const bool floating = model.floating();
  std::vector<Vector6>& c = data.A_B;
  Vector6 a_g = Vector6::Zero();
  a_g.head<3>().noalias() = data.X_PB[0].R.transpose() * model.gravity;
  if (floating) {
    // a_0 = -IA_0^-1 (pA_0 - f_base); tau[0:6] is a wrench on the base in B.
    data.llt_Mb.compute(data.U_tmp[0]);
    c[0] = data.llt_Mb.solve(Vector6(tau.head<6>() - data.F_B[0]));
  } else {
    c[0] = -a_g;
  }
  AbaAccelerationPass(model, data);
  if (floating) data.ddq.head<6>() = c[0] + a_g;
  return data.ddq;
}

}  // namespace orbitank
