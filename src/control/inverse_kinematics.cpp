#include "orbitank/control/inverse_kinematics.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/control/orientation_error.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {

namespace {
// The hard clamp keeps this fraction of the range inside each limit, so the tracking error of the
// joint loop does not carry the link past it.
constexpr double kClampInset = 0.005;
}  // namespace

InverseKinematics::InverseKinematics(const Model& model, ConstRefVectorX default_max_rate,
                                     const InverseKinematicsParams& params)
    : model_(model), params_(params), data_(model) {
  const int n = model.njoints;
  ORBITANK_THROW_UNLESS(model.tcp_frame >= 0, "inverse kinematics: model '", model.name,
                        "' has no TCP frame");
  params.Validate(ParamPath("inverse kinematics"), {n});
  max_rate_ =
      params.max_joint_rate.size() ? VectorX(params.max_joint_rate) : VectorX(default_max_rate);
  ORBITANK_THROW_UNLESS(max_rate_.size() == n, "inverse kinematics: max_joint_rate has size ",
                        max_rate_.size(), ", expected ", n);
  ORBITANK_THROW_UNLESS((max_rate_.array() > 0.0).all() && max_rate_.allFinite(),
                        "inverse kinematics: joint rate limits must be > 0");
  q_full_ = model.Neutral();
  q_ref_.setZero(n);
  dq_ref_.setZero(n);
  dq_ff_.setZero(n);
  dq_task_.setZero(n);
  dq0_.setZero(n);
  scratch_.setZero(n);
  q_posture_ = params.q_posture.size() ? params.q_posture : VectorX::Zero(n);
  if (HasLimits()) {
    const VectorX inset = kClampInset * (model.q_upper - model.q_lower);
    q_lo_ = model.q_lower + inset;
    q_hi_ = model.q_upper - inset;
  } else {
    q_lo_ = VectorX::Constant(n, -INFINITY);
    q_hi_ = VectorX::Constant(n, INFINITY);
  }
  J_full_.setZero(6, model.nv);
  J_.setZero(6, n);
  active_.setConstant(n, true);
  clamped_.setConstant(n, false);
  use_.setConstant(n, true);
}

bool InverseKinematics::HasLimits() const {
  const int n = model_.njoints;
  return model_.q_lower.size() == n && model_.q_upper.size() == n && model_.q_lower.allFinite() &&
         model_.q_upper.allFinite() && (model_.q_upper.array() > model_.q_lower.array()).all();
}

void InverseKinematics::Reset(ConstRefVectorX q_ref) {
  for (int j = 0; j < q_ref_.size(); ++j) {
    if (active_[j]) q_ref_[j] = std::max(q_lo_[j], std::min(q_hi_[j], q_ref[j]));
  }
  dq_ref_.setZero();
  dq_ff_.setZero();
  clamped_.setConstant(false);
  have_nav_ = false;  // the next Step starts from the reading
  if (params_.q_posture.size() == 0) q_posture_ = q_ref_;
}

void InverseKinematics::SetActiveJoints(const JointMask& active) {
  ORBITANK_THROW_UNLESS(active.size() == active_.size(), "inverse kinematics: joint mask has size ",
                        active.size(), ", expected ", active_.size());
  active_ = active;
}

void InverseKinematics::SetInactivePositions(ConstRefVectorX q) {
  ORBITANK_THROW_UNLESS(q.size() == q_ref_.size(), "inverse kinematics: positions have size ",
                        q.size(), ", expected ", q_ref_.size());
  for (int j = 0; j < q_ref_.size(); ++j) {
    if (!active_[j] && std::isfinite(q[j])) q_ref_[j] = q[j];
  }
}

void InverseKinematics::NullspaceMotion() {
  const bool limits = HasLimits();
  for (int j = 0; j < q_ref_.size(); ++j) {
    double v = params_.posture_gain * (q_posture_[j] - q_ref_[j]);
    if (limits) {  // push back inside the band next to a limit
      const double band = params_.limit_margin * (model_.q_upper[j] - model_.q_lower[j]);
      const double lo = model_.q_lower[j] + band, hi = model_.q_upper[j] - band;
      if (q_ref_[j] > hi) v -= params_.limit_gain * (q_ref_[j] - hi);
      if (q_ref_[j] < lo) v += params_.limit_gain * (lo - q_ref_[j]);
    }
    dq0_[j] = use_[j] ? v : 0.0;
  }
}

void InverseKinematics::Solve(const Vector6& tw) {
  for (int j = 0; j < J_.cols(); ++j) {
    if (!use_[j]) J_.col(j).setZero();  // the joint leaves the Jacobian and the null space
  }
  pinv_.Compute(J_, params_.damping, params_.singular_region);
  pinv_.Solve(J_, tw, dq_ref_);
  // Null-space motion: (I - J^+ J) dq_0.
  NullspaceMotion();
  const Vector6 Jz = J_ * dq0_;
  pinv_.Solve(J_, Jz, scratch_);
  dq_ref_ += dq0_ - scratch_;
  if (!dq_ref_.allFinite()) dq_ref_.setZero();
  // Rate limit (uniform scaling keeps the direction).
  double s = 1.0;
  for (int j = 0; j < dq_ref_.size(); ++j) {
    const double a = std::abs(dq_ref_[j]);
    if (a > max_rate_[j]) s = std::min(s, max_rate_[j] / a);
  }
  dq_ref_ *= s;
}

void InverseKinematics::FilterNavigation(const Isometry3& X_WB, const Vector6& V_B, double dt) {
  if (!have_nav_ || !(params_.navigation_time > 0.0) || !X_WB_.matrix().allFinite()) {
    X_WB_ = X_WB;
    have_nav_ = true;
    return;
  }
  // Predict with the body twist (X_WB' = X_WB exp(V_B dt), docs/notation.md), then correct.
  X_WB_.translation() += dt * (X_WB_.linear() * V_B.head<3>());
  const Vector3 w = dt * V_B.tail<3>();
  const double angle = w.norm();
  if (angle > 0.0) X_WB_.linear() = X_WB_.linear() * Eigen::AngleAxisd(angle, w / angle).matrix();
  const double a = 1.0 - std::exp(-dt / params_.navigation_time);
  X_WB_.translation() += a * (X_WB.translation() - X_WB_.translation());
  const Quaternion q_pred(X_WB_.linear()), q_meas(X_WB.linear());
  X_WB_.linear() = q_pred.normalized().slerp(a, q_meas.normalized()).toRotationMatrix();
}

const VectorX& InverseKinematics::Step(const Isometry3& X_WB, const Isometry3& X_WD,
                                       const Vector6& V_D, double dt, const Vector6& V_B) {
  const int n = model_.njoints;
  const int qo = model_.joint_q_offset();
  if (!(dt > 0.0 && std::isfinite(dt))) return q_ref_;
  if (model_.floating()) {
    FilterNavigation(X_WB, V_B, dt);
    q_full_.head<3>() = X_WB_.translation();
    q_full_.segment<4>(3) = Quaternion(X_WB_.linear()).normalized().coeffs();  // x y z w
  }
  q_full_.segment(qo, n) = q_ref_;
  ForwardKinematics(model_, data_, q_full_);
  FrameJacobian(model_, data_, model_.tcp_frame, ReferenceFrame::kWorld, J_full_);
  const PoseError err = ComputePoseError(data_.X_WF[model_.tcp_frame], X_WD);
  task_error_ = err.e;
  Vector6 tw_ff = V_D;
  if (model_.floating()) tw_ff.noalias() -= J_full_.leftCols<6>() * V_B;  // base reaction
  const Vector6 tw = tw_ff - params_.task_gain * err.e;
  clamped_.setConstant(false);
  use_ = active_;
  // Solve; a joint that would pass its hard limit lands on it and the others take over its part
  // of the task (at most n rounds, one joint more each).
  for (int round = 0; round <= n; ++round) {
    J_ = J_full_.rightCols(n);
    Vector6 tw_free = tw;
    for (int j = 0; j < n; ++j) {
      if (clamped_[j])
        tw_free -= J_.col(j) * ((std::clamp(q_ref_[j], q_lo_[j], q_hi_[j]) - q_ref_[j]) / dt);
    }
    Solve(tw_free);
    bool more = false;
    for (int j = 0; j < n; ++j) {
      if (!use_[j]) continue;
      const double next = q_ref_[j] + dt * dq_ref_[j];
      if (next > q_hi_[j] || next < q_lo_[j]) {
        clamped_[j] = true;
        use_[j] = false;
        more = true;
      }
    }
    if (!more) break;
  }
  for (int j = 0; j < n; ++j) {
    if (!active_[j]) {
      dq_ref_[j] = 0.0;
    } else if (clamped_[j]) {
      dq_ref_[j] = (std::clamp(q_ref_[j], q_lo_[j], q_hi_[j]) - q_ref_[j]) / dt;
    }
    if (active_[j]) q_ref_[j] = std::clamp(q_ref_[j] + dt * dq_ref_[j], q_lo_[j], q_hi_[j]);
  }
  // The open-loop part alone (no pose-error feedback, no null-space terms): its rate of change is
  // the joint acceleration the reference asks for, free of the navigation noise in e_x.
  pinv_.Solve(J_, tw_ff, dq_ff_);
  pinv_.Solve(J_, V_D, dq_task_);  // the task's own share, for the observer's standstill hold
  return q_ref_;
}

}  // namespace orbitank
