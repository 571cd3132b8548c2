// Frame Jacobians and J-dot times v (rows [linear; angular], docs/notation.md).
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/spatial/motion.hpp"
#include "detail.hpp"

namespace orbitank {

void FrameJacobian(const Model& model, const Data& data, int frame, ReferenceFrame rf,
                   RefMatrix6X J) {
  const Frame& fr = model.frames[static_cast<std::size_t>(frame)];
  const Isometry3& X_WF = data.X_WF[static_cast<std::size_t>(frame)];
  const Vector3 p_F = X_WF.translation();
  J.setZero();
  // Joint columns along the path to the root: revolute [a_W x (p_F - p_i); a_W], prismatic [a_W; 0].
  for (int b = fr.body; b > 0; b = model.parent[static_cast<std::size_t>(b)]) {
    const auto k = static_cast<std::size_t>(b);
    const Pose& X = data.X_W[k];
    const Vector3 a_W = X.R * model.axis[k];
    const int col = model.idx_v[k];
    if (model.joint_type[k] == JointType::kRevolute) {
      J.col(col).head<3>() = a_W.cross(p_F - X.p);
      J.col(col).tail<3>() = a_W;
    } else {
      J.col(col).head<3>() = a_W;
    }
  }
  if (model.floating()) {
    // Base twist (v_B, w_B) in B: pdot_F = R_WB v_B + (R_WB w_B) x r, r = p_F - p_WB;
    // omega_F = R_WB w_B. So [R_WB, -[r]x R_WB; 0, R_WB].
    const Pose& X0 = data.X_W[0];
    const Vector3 r = p_F - X0.p;
    J.block<3, 3>(0, 0) = X0.R;
    for (int c = 0; c < 3; ++c) {
      J.block<3, 1>(0, 3 + c) = X0.R.col(c).cross(r);
    }
    J.block<3, 3>(3, 3) = X0.R;
  }
  if (rf == ReferenceFrame::kLocal) {
    const Matrix3 Rt = X_WF.linear().transpose();
    const int nv = model.nv;
    for (int c = 0; c < nv; ++c) {
      const Vector3 lin = Rt * J.col(c).head<3>();
      const Vector3 ang = Rt * J.col(c).tail<3>();
      J.col(c).head<3>() = lin;
      J.col(c).tail<3>() = ang;
    }
  }
}

Vector6 FrameJdotV(const Model& model, Data& data, int frame, ReferenceFrame rf) {
  const Frame& fr = model.frames[static_cast<std::size_t>(frame)];
  // Bias accelerations (zero generalized acceleration, no gravity) along the path, in body
  // frames: a_i = X a_p + v_i x (S_i qd_i), a_base = 0 (the body twist derivative).
  // Walk root -> frame body; bodies off the path are not needed but the tree is topologically
  // ordered, so compute every body up to fr.body (cheap).
  data.A_B[0].setZero();
  for (int i = 1; i <= fr.body; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector6& Ap = data.A_B[static_cast<std::size_t>(model.parent[k])];
    Vector3 al;
    Vector3 aa;
    spatial::MotionToChild(data.X_PB[k], Ap.head<3>(), Ap.tail<3>(), al, aa);
    const double qd = data.v_last[model.idx_v[k]];
    const Vector3 s = qd * model.axis[k];
    const Vector6& Vi = data.V_B[k];
    if (model.joint_type[k] == JointType::kRevolute) {
      // (v, w) x (0, s) = (v x s, w x s)
      al += Vi.head<3>().cross(s);
      aa += Vi.tail<3>().cross(s);
    } else {
      // (v, w) x (s, 0) = (w x s, 0)
      al += Vi.tail<3>().cross(s);
    }
    data.A_B[k].head<3>() = al;
    data.A_B[k].tail<3>() = aa;
  }
  // Classical acceleration of the frame origin r (in body coordinates):
  // pdd = a_lin + a_ang x r + w x (v + w x r); omega_dot = a_ang.
  const auto kb = static_cast<std::size_t>(fr.body);
  const Vector6& A = data.A_B[kb];
  const Vector6& V = data.V_B[kb];
  const Vector3 r = fr.X_BF.translation();
  const Vector3 w = V.tail<3>();
  const Vector3 vr = V.head<3>() + w.cross(r);
  const Vector3 lin_b = A.head<3>() + A.tail<3>().cross(r) + w.cross(vr);
  const Vector3 ang_b = A.tail<3>();
  Vector6 out;
  if (rf == ReferenceFrame::kWorld) {
    const Matrix3& R = data.X_W[kb].R;
    out.head<3>() = R * lin_b;
    out.tail<3>() = R * ang_b;
  } else {
    const Matrix3 Rt = fr.X_BF.linear().transpose();
    out.head<3>() = Rt * lin_b;
    out.tail<3>() = Rt * ang_b;
  }
  return out;
}

}  // namespace orbitank
