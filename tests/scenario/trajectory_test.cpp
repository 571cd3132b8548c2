// Trajectories: rest-to-rest time scalings, point-to-point / waypoint / step references, their
// derivatives against finite differences, slerp, and the stretching that enforces the limits.
#include <gtest/gtest.h>

#include <cmath>

#include "orbitank/scenario/trajectory.hpp"

namespace orbitank {
namespace {

TEST(TimeScaling, BoundaryConditionsAndDerivatives) {
  for (TimeScaling k : {TimeScaling::kQuintic, TimeScaling::kSeptic}) {
    const ScalingValue a = EvaluateScaling(k, 1e-9), b = EvaluateScaling(k, 1.0 - 1e-9);
    EXPECT_NEAR(a.s, 0.0, 1e-12);
    EXPECT_NEAR(b.s, 1.0, 1e-12);
    EXPECT_NEAR(a.ds, 0.0, 1e-9);
    EXPECT_NEAR(b.ds, 0.0, 1e-9);
    EXPECT_NEAR(a.dds, 0.0, 1e-6);
    EXPECT_NEAR(b.dds, 0.0, 1e-6);
    EXPECT_NEAR(EvaluateScaling(k, 0.5).s, 0.5, 1e-12);  // both are point-symmetric
    // Derivatives against central differences.
    const double h = 1e-6;
    for (double tau = 0.05; tau < 1.0; tau += 0.1) {
      const ScalingValue m = EvaluateScaling(k, tau - h), c = EvaluateScaling(k, tau),
                         p = EvaluateScaling(k, tau + h);
      EXPECT_NEAR(c.ds, (p.s - m.s) / (2 * h), 1e-6);
      EXPECT_NEAR(c.dds, (p.ds - m.ds) / (2 * h), 1e-5);
      EXPECT_NEAR(c.ddds, (p.dds - m.dds) / (2 * h), 1e-4);
    }
  }
  // Septic: jerk continuous, zero at both ends; quintic: jerk 60 at the ends.
  EXPECT_NEAR(EvaluateScaling(TimeScaling::kSeptic, 1e-9).ddds, 0.0, 1e-5);
  EXPECT_NEAR(EvaluateScaling(TimeScaling::kQuintic, 1e-9).ddds, 60.0, 1e-5);
  // Known peaks: quintic 15/8 at tau = 1/2, 10/sqrt(3) acceleration; septic 35/16.
  EXPECT_NEAR(PeakScaling(TimeScaling::kQuintic).velocity, 15.0 / 8.0, 1e-6);
  EXPECT_NEAR(PeakScaling(TimeScaling::kQuintic).acceleration, 10.0 / std::sqrt(3.0), 1e-4);
  EXPECT_NEAR(PeakScaling(TimeScaling::kQuintic).jerk, 60.0, 1e-6);
  EXPECT_NEAR(PeakScaling(TimeScaling::kSeptic).velocity, 35.0 / 16.0, 1e-6);
}

Isometry3 StartPose() {
  Isometry3 X = Isometry3::Identity();
  X.translation() = Vector3(1.0, -0.2, 0.8);
  X.linear() = Eigen::AngleAxisd(0.7, Vector3(1, 2, 3).normalized()).toRotationMatrix();
  return X;
}

TEST(Trajectory, PointToPointReachesTheGoalWithConsistentDerivatives) {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kPointToPoint;
  c.start = 0.5;
  c.position = Vector3(0.1, 0.05, -0.2);
  c.rotation = Vector3(0.0, 0.3, 0.2);
  c.duration = 6.0;
  c.max_linear_velocity = 1.0;  // not limiting here
  c.max_angular_velocity = 1.0;
  const Isometry3 X0 = StartPose();
  const Trajectory traj = Trajectory::Build(c, X0);
  ASSERT_EQ(traj.segments().size(), 1u);
  EXPECT_DOUBLE_EQ(traj.end_time(), 6.5);
  PoseReference r;
  traj.Evaluate(0.0, &r);
  EXPECT_TRUE(r.p.isApprox(X0.translation(), 1e-14));
  traj.Evaluate(10.0, &r);
  EXPECT_TRUE(r.p.isApprox(X0.translation() + c.position, 1e-12));
  const Quaternion q_goal =
      Quaternion(Eigen::AngleAxisd(c.rotation.norm(), c.rotation.normalized())) *
      Quaternion(X0.rotation());
  EXPECT_NEAR(std::abs(r.q.dot(q_goal)), 1.0, 1e-12);
  EXPECT_TRUE(r.v.isZero(0.0));
  // Velocity and acceleration against finite differences of the pose.
  const double h = 1e-5;
  for (double t = 0.7; t < 6.4; t += 0.37) {
    PoseReference m, p, c0;
    traj.Evaluate(t - h, &m);
    traj.Evaluate(t, &c0);
    traj.Evaluate(t + h, &p);
    EXPECT_TRUE(c0.v.head<3>().isApprox((p.p - m.p) / (2 * h), 1e-6));
    const Eigen::AngleAxisd dq(p.q * m.q.conjugate());  // world-axes angular velocity
    EXPECT_TRUE(c0.v.tail<3>().isApprox(dq.axis() * dq.angle() / (2 * h), 1e-5)) << t;
    EXPECT_TRUE(c0.a.isApprox((p.v - m.v) / (2 * h), 1e-4));
  }
  // Slerp with the same time scaling: halfway in time = halfway in angle.
  traj.Evaluate(0.5 + 3.0, &r);
  const Eigen::AngleAxisd half(r.q * Quaternion(X0.rotation()).conjugate());
  EXPECT_NEAR(half.angle(), 0.5 * c.rotation.norm(), 1e-12);
  EXPECT_TRUE(r.p.isApprox(X0.translation() + 0.5 * c.position, 1e-12));
}

// A new goal mid-motion (a goal event): the position blends from the moving reference to the
// goal without a jump in position, velocity or acceleration; the orientation keeps its plan; the
// plan after the goal (here the second waypoint) is dropped.
TEST(Trajectory, NewGoalMidMotionBlendsWithoutAJump) {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kWaypoints;
  c.start = 0.5;
  c.max_linear_velocity = 1.0;
  c.max_angular_velocity = 1.0;
  c.waypoints.resize(2);
  c.waypoints[0].position = Vector3(0.1, 0.0, 0.0);
  c.waypoints[0].rotation = Vector3(0.0, 0.0, 0.3);
  c.waypoints[0].duration = 4.0;
  c.waypoints[1].position = Vector3(0.1, 0.1, 0.0);
  c.waypoints[1].duration = 2.0;
  const Isometry3 X0 = StartPose();
  const Trajectory plan = Trajectory::Build(c, X0);
  Trajectory traj = plan;
  const Vector3 goal(0.0, -0.05, 0.05);
  traj.AddGoal(2.0, goal, 3.0, c);  // mid-way through the first waypoint
  ASSERT_EQ(traj.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(traj.end_time(), 5.0);
  PoseReference a, b;
  for (double t : {1.0, 2.0 - 1e-9}) {  // before the goal: the plan
    plan.Evaluate(t, &a);
    traj.Evaluate(t, &b);
    EXPECT_TRUE(a.p.isApprox(b.p, 1e-12));
  }
  // At the goal's time: position, velocity and acceleration continuous.
  traj.Evaluate(2.0 - 1e-7, &a);
  traj.Evaluate(2.0 + 1e-7, &b);
  EXPECT_LT((a.p - b.p).norm(), 1e-7);
  EXPECT_GT(a.v.head<3>().norm(), 0.01);  // the plan was moving
  EXPECT_LT((a.v - b.v).norm(), 1e-5);
  EXPECT_LT((a.a - b.a).norm(), 1e-4);
  // Derivatives consistent during the blend.
  const double h = 1e-5;
  for (double t = 2.05; t < 5.0; t += 0.31) {
    PoseReference m, p, c0;
    traj.Evaluate(t - h, &m);
    traj.Evaluate(t, &c0);
    traj.Evaluate(t + h, &p);
    EXPECT_TRUE(c0.v.head<3>().isApprox((p.p - m.p) / (2 * h), 1e-6)) << t;
    EXPECT_TRUE(c0.a.head<3>().isApprox((p.v.head<3>() - m.v.head<3>()) / (2 * h), 1e-4)) << t;
  }
  // At rest at the goal; the orientation is the first waypoint's, the second one is gone.
  traj.Evaluate(5.0, &b);
  EXPECT_TRUE(b.p.isApprox(X0.translation() + goal, 1e-12));
  EXPECT_TRUE(b.v.isZero(1e-12));
  plan.Evaluate(4.5, &a);
  EXPECT_NEAR(std::abs(a.q.dot(b.q)), 1.0, 1e-12);
  traj.Evaluate(20.0, &b);
  EXPECT_TRUE(b.p.isApprox(X0.translation() + goal, 1e-12));
  // Too short for the Cartesian limit: stretched; a goal before the motion starts blends from
  // the start pose at rest.
  TrajectoryConfig slow = c;
  slow.max_linear_velocity = 0.01;
  Trajectory early = Trajectory::Build(c, X0);
  early.AddGoal(0.2, goal, 1.0, slow);
  ASSERT_EQ(early.segments().size(), 1u);
  EXPECT_GT(early.segments()[0].duration, 1.0 * 0.0707 / 0.01);
  early.Evaluate(0.2, &b);
  EXPECT_TRUE(b.p.isApprox(X0.translation(), 1e-12));
}

TEST(Trajectory, LimitsStretchTheDuration) {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kPointToPoint;
  c.position = Vector3(0.3, 0, 0);
  c.duration = 1.0;
  c.max_linear_velocity = 0.1;
  c.max_linear_acceleration = 100;
  c.max_linear_jerk = 1000;
  const Trajectory traj = Trajectory::Build(c, StartPose());
  const double T = traj.segments()[0].duration;
  EXPECT_NEAR(T, 15.0 / 8.0 * 0.3 / 0.1, 1e-9);
  EXPECT_NEAR(traj.stretch(), T / 1.0, 1e-12);
  // Sampled peak speed respects the limit.
  double vmax = 0.0;
  PoseReference r;
  for (double t = 0; t < traj.end_time(); t += 1e-3) {
    traj.Evaluate(t, &r);
    vmax = std::max(vmax, r.v.head<3>().norm());
  }
  EXPECT_LE(vmax, 0.1 + 1e-9);
  EXPECT_GT(vmax, 0.0999);
  // Jerk limit: T >= cbrt(60 L / j_max).
  c.max_linear_velocity = 100;
  c.max_linear_jerk = 0.5;
  EXPECT_NEAR(Trajectory::Build(c, StartPose()).segments()[0].duration, std::cbrt(60.0 * 0.3 / 0.5),
              1e-9);
  // Joint speed callback: a ratio of 2 at the requested timing doubles it (plus margin).
  c.max_linear_jerk = 1000;
  int calls = 0;
  const Trajectory slow = Trajectory::Build(c, StartPose(), [&](const Trajectory& t) {
    ++calls;
    return 2.0 / t.segments()[0].duration;  // ratio falls as 1/T, like a joint speed
  });
  EXPECT_GE(calls, 2);
  EXPECT_GE(slow.segments()[0].duration, 2.0);
  EXPECT_LE(slow.segments()[0].duration, 2.2);
}

TEST(Trajectory, StepAndWaypoints) {
  TrajectoryConfig c;
  c.kind = TrajectoryKind::kStep;
  c.start = 0.2;
  c.position = Vector3(0.05, 0, 0);
  const Isometry3 X0 = StartPose();
  const Trajectory step = Trajectory::Build(c, X0);
  EXPECT_TRUE(step.is_step());
  PoseReference r;
  step.Evaluate(0.1999, &r);
  EXPECT_TRUE(r.p.isApprox(X0.translation()));
  step.Evaluate(0.2, &r);
  EXPECT_TRUE(r.p.isApprox(X0.translation() + c.position));
  EXPECT_TRUE(r.v.isZero(0.0));

  c.kind = TrajectoryKind::kWaypoints;
  c.start = 0.0;
  c.max_linear_velocity = 10;
  c.waypoints = {WaypointConfig{Vector3(0, 0, -0.05), Vector3::Zero(), 1.0, 0.5},
                 WaypointConfig{Vector3(0, 0.1, -0.05), Vector3(0, 0, 0.1), 2.0, 0.0}};
  c.frame = OffsetFrame::kTcp;
  const Trajectory wp = Trajectory::Build(c, X0);
  ASSERT_EQ(wp.segments().size(), 2u);
  EXPECT_DOUBLE_EQ(wp.segments()[1].t0, 1.5);
  EXPECT_DOUBLE_EQ(wp.end_time(), 3.5);
  wp.Evaluate(1.2, &r);  // holding at waypoint 1; offsets are in the start TCP axes
  EXPECT_TRUE(r.p.isApprox(X0.translation() + X0.rotation() * Vector3(0, 0, -0.05), 1e-12));
  EXPECT_TRUE(r.v.isZero(0.0));
  // Continuity at the segment boundary.
  PoseReference a, b;
  wp.Evaluate(1.5 - 1e-9, &a);
  wp.Evaluate(1.5 + 1e-9, &b);
  EXPECT_TRUE(a.p.isApprox(b.p, 1e-9));
  wp.Evaluate(100.0, &r);
  EXPECT_TRUE(r.p.isApprox(X0.translation() + X0.rotation() * Vector3(0, 0.1, -0.05), 1e-12));
}

}  // namespace
}  // namespace orbitank
