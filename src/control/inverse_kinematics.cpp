#include "orbitank/control/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "orbitank/common/error.hpp"
#include "orbitank/control/orientation_error.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {

InverseKinematics::InverseKinematics(const Model& model, ConstRefVectorX default_max_rate,
                                     const InverseKinematicsParams& params)
    : model_(model), params_(params), data_(model) {
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(model.tcp_frame >= 0, "inverse kinematics: model '", model.name,
                        "' has no TCP frame");
  params.Validate(ParamPath("inverse kinematics"), {n});
  max_rate_ = params.max_joint_rate.size() ? VectorX(params.max_joint_rate) : VectorX(default_max_rate);
  ORBITANK_THROW_UNLESS(max_rate_.size() == n, "inverse kinematics: max_joint_rate has size ",
                        max_rate_.size(), ", expected ", n);
  ORBITANK_THROW_UNLESS((max_rate_.array() > 0.0).all() && max_rate_.allFinite(),
                        "inverse kinematics: joint rate limits must be > 0");
  q_full_ = model.Neutral();
  q_ref_.setZero(n);
  dq_ref_.setZero(n);
  q_posture_ = params.q_posture.size() ? params.q_posture : VectorX::Zero(n);
  J_full_.setZero(6, model.nv);
  J_.setZero(6, n);
}

void InverseKinematics::Reset(ConstRefVectorX q_ref) {
  q_ref_ = q_ref;
  dq_ref_.setZero();
  if (params_.q_posture.size() == 0) q_posture_ = q_ref;
}

const VectorX& InverseKinematics::Step(const Isometry3& X_WB, const Isometry3& X_WD,
                                       const Vector6& V_D, double dt) {
  const int n = model_.njoints;
  const int qo = model_.joint_q_offset();
  if (model_.floating()) {
    q_full_.head<3>() = X_WB.translation();
    q_full_.segment<4>(3) = Quaternion(X_WB.linear()).normalized().coeffs();  // x y z w
  }
  q_full_.segment(qo, n) = q_ref_;
  ForwardKinematics(model_, data_, q_full_);
  FrameJacobian(model_, data_, model_.tcp_frame, ReferenceFrame::kWorld, J_full_);
  J_ = J_full_.rightCols(n);
  const PoseError err = ComputePoseError(data_.X_WF[model_.tcp_frame], X_WD);
  task_error_ = err.e;
  const Vector6 tw = V_D - params_.task_gain * err.e;
  // Damped least squares: J^+ = J^T (J J^T + lambda^2 I)^-1.
  Matrix6 A;
  A.noalias() = J_ * J_.transpose();
  A.diagonal().array() += params_.damping * params_.damping;
  Eigen::LDLT<Matrix6> ldlt(A);
  const Vector6 y = ldlt.solve(tw);
  dq_ref_.noalias() = J_.transpose() * y;
  // Null-space posture task: (I - J^+ J) k_0 (q_posture - q_ref).
  for (int j = 0; j < n; ++j) dq_ref_[j] += params_.posture_gain * (q_posture_[j] - q_ref_[j]);
  Vector6 Jz = Vector6::Zero();
  for (int j = 0; j < n; ++j) Jz += J_.col(j) * (params_.posture_gain * (q_posture_[j] - q_ref_[j]));
  const Vector6 yz = ldlt.solve(Jz);
  dq_ref_.noalias() -= J_.transpose() * yz;
  // Rate limit (uniform scaling keeps the direction).
  double s = 1.0;
  for (int j = 0; j < n; ++j) {
    const double a = std::abs(dq_ref_[j]);
    if (a > max_rate_[j]) s = std::min(s, max_rate_[j] / a);
  }
  if (!dq_ref_.allFinite()) dq_ref_.setZero();
  dq_ref_ *= s;
  q_ref_ += dt * dq_ref_;
  for (int j = 0; j < n; ++j) {
    if (model_.q_lower.size() == n && model_.q_upper.size() == n) {
      q_ref_[j] = std::max(model_.q_lower[j], std::min(model_.q_upper[j], q_ref_[j]));
    }
  }
  return q_ref_;
}

}  // namespace orbitank
