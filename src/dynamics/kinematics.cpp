// Forward kinematics: body and frame poses, body velocities.
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/spatial/joint_placement.hpp"
#include "orbitank/spatial/motion.hpp"
#include "detail.hpp"

namespace orbitank {
namespace detail {

void ComputePlacements(const Model& model, Data& data, ConstRefVectorX q) {
  Pose& X0 = data.X_PB[0];
  if (model.floating()) {
    // q = [p_WB, quaternion x y z w, joints]; Eigen stores quaternion coefficients as x y z w.
    const Eigen::Map<const Quaternion> quat(q.data() + 3);
    X0.R = quat.normalized().toRotationMatrix();
    X0.p = q.head<3>();
  } else {
    X0 = Pose::FromIsometry(model.X_W_base);
  }
  const int nb = model.nbodies;
  for (int i = 1; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    spatial::JointPlacement(data.X_PJ[k], model.joint_type[k], model.axis[k], data.axis_kind[k],
                            q[model.idx_q[k]], data.X_PB[k]);
  }
}

void ComputeWorldPoses(const Model& model, Data& data) {
  const int nb = model.nbodies;
  data.X_W[0] = data.X_PB[0];
  data.X_W[0].ToIsometry(data.X_WB[0]);
  for (int i = 1; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Pose& Xp = data.X_W[static_cast<std::size_t>(model.parent[k])];
    Pose& X = data.X_W[k];
    X.R.noalias() = Xp.R * data.X_PB[k].R;
    X.p.noalias() = Xp.R * data.X_PB[k].p;
    X.p += Xp.p;
    X.ToIsometry(data.X_WB[k]);
  }
  for (std::size_t f = 0; f < model.frames.size(); ++f) {
    const Frame& fr = model.frames[f];
    const Pose& Xb = data.X_W[static_cast<std::size_t>(fr.body)];
    Isometry3& out = data.X_WF[f];
    out.linear().noalias() = Xb.R * fr.X_BF.linear();
    out.translation().noalias() = Xb.R * fr.X_BF.translation();
    out.translation() += Xb.p;
  }
}

void ComputeVelocities(const Model& model, Data& data, ConstRefVectorX v) {
  if (model.floating()) {
    data.V_B[0] = v.head<6>();
  } else {
    data.V_B[0].setZero();
  }
  const int nb = model.nbodies;
  for (int i = 1; i < nb; ++i) {
    const auto k = static_cast<std::size_t>(i);
    const Vector6& Vp = data.V_B[static_cast<std::size_t>(model.parent[k])];
    Vector3 vi;
    Vector3 wi;
    spatial::MotionToChild(data.X_PB[k], Vp.head<3>(), Vp.tail<3>(), vi, wi);
    const double qd = v[model.idx_v[k]];
    if (model.joint_type[k] == JointType::kRevolute) {
      wi += qd * model.axis[k];
    } else {
      vi += qd * model.axis[k];
    }
    data.V_B[k].head<3>() = vi;
    data.V_B[k].tail<3>() = wi;
  }
}

}  // namespace detail

void ForwardKinematics(const Model& model, Data& data, ConstRefVectorX q) {
  detail::ComputePlacements(model, data, q);
  detail::ComputeWorldPoses(model, data);
}

void ForwardKinematics(const Model& model, Data& data, ConstRefVectorX q, ConstRefVectorX v) {
  detail::ComputePlacements(model, data, q);
  detail::ComputeWorldPoses(model, data);
  detail::ComputeVelocities(model, data, v);
  data.v_last = v;
}

}  // namespace orbitank
