#include "orbitank/scenario/motion_check.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/model/data.hpp"

namespace orbitank {

namespace {

// Reach tolerances: well below the accuracy targets of the built-in scenarios (mm).
constexpr double kReachPosition = 1e-3;     // [m]
constexpr double kReachOrientation = 1e-2;  // [rad]

Vector6 ReachError(const Isometry3& target, const Isometry3& X) {
  Vector6 e;
  e.head<3>() = target.translation() - X.translation();
  const Eigen::AngleAxisd aa(Quaternion(target.rotation()) * Quaternion(X.rotation()).conjugate());
  e.tail<3>() = aa.axis() * aa.angle();
  return e;
}

}  // namespace

ReachResult ClosestReach(const Robot& robot, ConstRefVectorX q_joints0, const Isometry3& target) {
  const Model& model = robot.model;
  const int n = model.njoints, off = model.joint_v_offset(), qoff = model.joint_q_offset();
  Data data(model);
  VectorX q = model.Neutral();
  q.segment(qoff, n) = q_joints0;
  Matrix6X J(6, model.nv);
  const auto tcp = static_cast<std::size_t>(model.tcp_frame);
  ReachResult best{1e300, 1e300};
  // Damped least squares with joint limits (clamped); the damping grows when a step fails.
  double lambda = 1e-4;
  for (int it = 0; it < 300; ++it) {
    ForwardKinematics(model, data, q);
    const Vector6 e = ReachError(target, data.X_WF[tcp]);
    const double cost = e.head<3>().norm() + 0.1 * e.tail<3>().norm();
    if (cost < best.position_error + 0.1 * best.orientation_error)
      best = {e.head<3>().norm(), e.tail<3>().norm()};
    if (best.position_error < 1e-6 && best.orientation_error < 1e-5) break;
    FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
    const Matrix6X Ja = J.middleCols(off, n);
    Matrix6 A = Ja * Ja.transpose();
    A.diagonal().array() += lambda;
    VectorX step = Ja.transpose() * A.ldlt().solve(e);
    const double big = step.cwiseAbs().maxCoeff();
    if (big > 0.2) step *= 0.2 / big;  // stay local
    auto qj = q.segment(qoff, n);
    qj = (qj + step).cwiseMax(model.q_lower).cwiseMin(model.q_upper);
    lambda = std::min(1e-1, lambda * 1.05);
  }
  return best;
}

std::string MotionProblem(const Scenario& s, const Robot& robot, const Trajectory& traj) {
  std::ostringstream o;
  if (traj.end_time() > s.duration + 1e-9) {
    o << "the motion ends at t = " << traj.end_time() << " s";
    if (traj.stretch() > 1.0 + 1e-9)
      o << " (stretched x" << traj.stretch() << " by the velocity limits)";
    o << ", after duration = " << s.duration << " s: it cannot be executed within the run";
    return o.str();
  }
  const VectorX q0 = robot.q_home;
  for (std::size_t i = 0; i < traj.segments().size(); ++i) {
    const auto& seg = traj.segments()[i];
    Isometry3 target = Isometry3::Identity();
    target.linear() = seg.q1.toRotationMatrix();
    target.translation() = seg.p1;
    const ReachResult r = ClosestReach(robot, q0, target);
    if (r.position_error > kReachPosition || r.orientation_error > kReachOrientation) {
      o << "target " << i + 1 << " is outside the reachable workspace: the TCP gets no closer than "
        << r.position_error * 1e3 << " mm / " << r.orientation_error << " rad (joint limits, base"
        << " at its start pose)";
      return o.str();
    }
  }
  return "";
}

void RequireExecutableMotion(const Scenario& s, const Robot& robot, const Trajectory& traj) {
  if (s.thresholds.allow_unexecutable_motion) return;
  const std::string why = MotionProblem(s, robot, traj);
  ORBITANK_THROW_UNLESS(why.empty(), s.source, ": ", why,
                        " (change the motion or duration, or set"
                        " thresholds.allow_unexecutable_motion: true to run it anyway)");
}

}  // namespace orbitank
