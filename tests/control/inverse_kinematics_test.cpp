// Inverse kinematics of the position mode: exact convergence away from singularities, large
// rotations, waypoint paths (circle), singular targets, joint limits and the active-joint mask.
#include "orbitank/control/inverse_kinematics.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "orbitank/control/orientation_error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kDt = 3.0 / 4000.0;  // the model rate of the cascade

struct IkFixture {
  explicit IkFixture(const InverseKinematicsParams& p = {})
      : robot(LoadBuiltinRobot()), data(robot.model), ik(robot.model, Rates(robot), p) {
    ik.Reset(robot.q_home);
    X_WD = Tcp(robot.q_home);
  }
  static VectorX Rates(const Robot& r) {
    return VectorX::Constant(r.model.njoints, r.drives[0].soft_velocity_limit);
  }
  Isometry3 Tcp(const VectorX& q) {
    VectorX qf = robot.model.Neutral();
    qf.segment(robot.model.joint_q_offset(), robot.model.njoints) = q;
    ForwardKinematics(robot.model, data, qf);
    return data.X_WF[robot.model.tcp_frame];
  }
  // Pose error of the IK's reference configuration against X.
  PoseError ErrorTo(const Isometry3& X) { return ComputePoseError(Tcp(ik.q_ref()), X); }
  bool WithinLimits(double slack = 0.0) const {
    return (ik.q_ref().array() >= robot.model.q_lower.array() - slack).all() &&
           (ik.q_ref().array() <= robot.model.q_upper.array() + slack).all();
  }
  Robot robot;
  Data data;
  InverseKinematics ik;
  Isometry3 X_WD;
  const Isometry3 X_WB = Isometry3::Identity();
};

TEST(InverseKinematics, ConvergesExactlyToALargeRotationAndTranslation) {
  IkFixture f;
  // A reachable goal (from a joint configuration) 0.15 m and 1 rad away from home.
  VectorX q_goal = f.robot.q_home;
  q_goal += (VectorX(7) << 0.2, -0.1, 0.3, 0.35, 0.6, -0.3, 0.5).finished();
  const Isometry3 goal = f.Tcp(q_goal);
  const PoseError e0 = f.ErrorTo(goal);
  ASSERT_GT(e0.e.head<3>().norm(), 0.15);
  ASSERT_GT(e0.angle, 1.0);
  for (int k = 0; k < 20000; ++k) f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
  const PoseError e = f.ErrorTo(goal);
  // Exact (not a damped least-squares bias of 0.1-1 mm): only rounding remains.
  EXPECT_LT(e.e.head<3>().norm(), 1e-9);
  EXPECT_LT(e.angle, 1e-9);
  EXPECT_FALSE(f.ik.damped());
  EXPECT_TRUE(f.WithinLimits());
}

TEST(InverseKinematics, TracksAnEightCentimetreCircleContinuously) {
  IkFixture f;
  const Vector3 c = f.X_WD.translation() - Vector3(0.08, 0.0, 0.0);
  const double T = 8.0, w = 2.0 * kPi / T;
  double max_err = 0.0, max_step = 0.0;
  VectorX q_prev = f.ik.q_ref();
  for (double t = 0.0; t < T; t += kDt) {
    Isometry3 X = f.X_WD;
    X.translation() = c + 0.08 * Vector3(std::cos(w * t), std::sin(w * t), 0.0);
    Vector6 V = Vector6::Zero();
    V.head<3>() = 0.08 * w * Vector3(-std::sin(w * t), std::cos(w * t), 0.0);
    f.ik.Step(f.X_WB, X, V, kDt);
    X.translation() = c + 0.08 * Vector3(std::cos(w * (t + kDt)), std::sin(w * (t + kDt)), 0.0);
    max_err = std::max(max_err, f.ErrorTo(X).e.norm());
    max_step = std::max(max_step, (f.ik.q_ref() - q_prev).cwiseAbs().maxCoeff());
    q_prev = f.ik.q_ref();
  }
  // On the circle one step ahead up to the discretization lag a dt / K_ik = 1.8 um
  // (a = 0.08 w^2 centripetal).
  EXPECT_LT(max_err, 0.08 * w * w * kDt / 20.0 * 1.5);
  EXPECT_LT(max_step, 0.35 * kDt + 1e-12);  // continuous: within the rate limit per step
  EXPECT_TRUE(f.WithinLimits());
}

TEST(InverseKinematics, StaysBoundedAndFiniteAtAndBeyondTheWorkspaceBoundary) {
  IkFixture f;
  // Stretched arm (q = 0 is the straight singular pose) and a goal 0.5 m beyond reach.
  f.ik.Reset(VectorX::Zero(7));
  Isometry3 goal = f.Tcp(VectorX::Zero(7));
  goal.translation().z() += 0.5;
  double max_rate = 0.0;
  for (int k = 0; k < 4000; ++k) {
    f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
    ASSERT_TRUE(f.ik.q_ref().allFinite());
    max_rate = std::max(max_rate, f.ik.dq_ref().cwiseAbs().maxCoeff());
  }
  EXPECT_TRUE(f.ik.damped());
  EXPECT_LE(max_rate, 0.3491);
  EXPECT_TRUE(f.WithinLimits());
}

TEST(InverseKinematics, KeepsJointLimitsWithFlagAndAvoidsThemInTheNullSpace) {
  IkFixture f;
  const Model& m = f.robot.model;
  // A goal whose joint-space solution near home would need joint 4 past its limit (-2.094): the
  // arm folded further than the joint allows.
  VectorX q_far = f.robot.q_home;
  q_far[3] = m.q_lower[3] - 0.3;
  const Isometry3 goal = f.Tcp(q_far);
  bool flagged = false;
  for (int k = 0; k < 20000; ++k) {
    f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
    flagged = flagged || f.ik.any_limit_clamped();
    ASSERT_TRUE(f.WithinLimits()) << "step " << k;
  }
  EXPECT_TRUE(flagged);
  // Near a limit but reachable: joint 3 within 4 % of its range of the upper limit and the
  // posture asking to stay there. (Joint 4 cannot be helped: on this S-R-S arm the elbow angle
  // follows from the wrist distance.) The null-space push-back moves joint 3 back inside while
  // the pose stays exact; without it (limit gain 0) joint 3 stays where the posture holds it.
  VectorX q_near = f.robot.q_home;
  const double range = m.q_upper[2] - m.q_lower[2];
  q_near[2] = m.q_upper[2] - 0.04 * range;
  for (double gain : {10.0, 0.0}) {
    InverseKinematicsParams p;
    p.q_posture = q_near;
    p.limit_gain = gain;
    IkFixture g(p);
    g.ik.Reset(q_near);
    const Isometry3 goal2 = g.Tcp(q_near);
    for (int k = 0; k < 20000; ++k) g.ik.Step(g.X_WB, goal2, Vector6::Zero(), kDt);
    EXPECT_LT(g.ErrorTo(goal2).e.norm(), 1e-9);
    EXPECT_FALSE(g.ik.any_limit_clamped());
    if (gain > 0.0) {
      EXPECT_LT(g.ik.q_ref()[2], q_near[2] - 0.001 * range);
    } else {
      EXPECT_NEAR(g.ik.q_ref()[2], q_near[2], 1e-9);
    }
  }
}

TEST(InverseKinematics, InactiveJointsLeaveTheSolution) {
  IkFixture f;
  JointMask active = JointMask::Constant(7, true);
  active[2] = false;  // joint 3: the redundant elbow rotation
  f.ik.SetActiveJoints(active);
  VectorX q_fixed = f.robot.q_home;
  q_fixed[2] = 0.1;
  f.ik.SetInactivePositions(q_fixed);
  Isometry3 goal = f.X_WD;
  goal.translation() += Vector3(0.05, 0.05, -0.03);
  for (int k = 0; k < 20000; ++k) {
    f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
    ASSERT_EQ(f.ik.q_ref()[2], 0.1);
    ASSERT_EQ(f.ik.dq_ref()[2], 0.0);
  }
  EXPECT_LT(f.ErrorTo(goal).e.norm(), 1e-9);  // six joints still reach a 6-D goal
  EXPECT_THROW(f.ik.SetActiveJoints(JointMask::Constant(3, true)), ConfigError);
}

// Navigation noise (0.1 mm white on the base position reading, as in robustness/*) must not
// reach the joint loop's rate and acceleration references: with the raw reading the pose-error
// feedback K_ik e_x turned it into dq_ref noise (and its difference into 20 Nm of acceleration
// feed-forward, robustness/position_heavy_soft: 2.95 Nm torque ripple).
double DqRefNoise(double navigation_time, double* max_ff) {
  InverseKinematicsParams p;
  p.navigation_time = navigation_time;
  IkFixture f(p);
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-4);
  double sum = 0.0;
  int n = 0;
  *max_ff = 0.0;
  for (int k = 0; k < 4000; ++k) {
    Isometry3 X_WB = f.X_WB;
    X_WB.translation() += Vector3(noise(rng), noise(rng), noise(rng));
    f.ik.Step(X_WB, f.X_WD, Vector6::Zero(), kDt);
    *max_ff = std::max(*max_ff, f.ik.dq_feedforward().cwiseAbs().maxCoeff());
    if (k < 1000) continue;  // settled
    sum += f.ik.dq_ref().squaredNorm();
    ++n;
  }
  return std::sqrt(sum / n);
}

TEST(InverseKinematics, NavigationNoiseStaysOutOfTheRateReferences) {
  double ff_raw = 0.0, ff = 0.0;
  const double raw = DqRefNoise(0.0, &ff_raw), filtered = DqRefNoise(0.05, &ff);
  EXPECT_GT(raw, 1e-3);  // K_ik sigma / reach: the raw reading's effect is visible
  EXPECT_LT(filtered, raw / 8.0);
  // The open-loop rate (what the acceleration feed-forward differentiates) sees no pose error.
  EXPECT_EQ(ff_raw, 0.0);
  EXPECT_EQ(ff, 0.0);
}

// Worst TCP pose error (at the true base pose) while the base moves and the readings are exact.
double MovingBaseError(double navigation_time) {
  InverseKinematicsParams p;
  p.navigation_time = navigation_time;
  IkFixture f(p);
  Vector6 V_B;
  V_B << 0.01, -0.005, 0.002, 0.0, 0.0, 0.02;  // body twist: 1 cm/s, 1.1 deg/s yaw
  Isometry3 X_WB = f.X_WB;
  VectorX qf = f.robot.model.Neutral();
  const int n = f.robot.model.njoints, qo = f.robot.model.joint_q_offset();
  double worst = 0.0;
  for (int k = 0; k < 4000; ++k) {
    // Exact readings of a base moving with V_B: X_WB' = X_WB exp(V_B dt).
    X_WB.translation() += kDt * (X_WB.linear() * V_B.head<3>());
    X_WB.linear() = X_WB.linear() * Eigen::AngleAxisd(kDt * 0.02, Vector3::UnitZ()).matrix();
    f.ik.Step(X_WB, f.X_WD, Vector6::Zero(), kDt, V_B);
    if (k < 1000) continue;
    qf.head<3>() = X_WB.translation();
    qf.segment<4>(3) = Quaternion(X_WB.linear()).coeffs();
    qf.segment(qo, n) = f.ik.q_ref();
    ForwardKinematics(f.robot.model, f.data, qf);
    worst =
        std::max(worst, ComputePoseError(f.data.X_WF[f.robot.model.tcp_frame], f.X_WD).e.norm());
  }
  return worst;
}

TEST(InverseKinematics, FilteredNavigationFollowsAMovingBaseWithoutLag) {
  // The prediction with the twist carries the pose between readings: the same error as with the
  // raw reading (a first-order filter without it would lag 0.05 s x 1 cm/s = 0.5 mm).
  const double raw = MovingBaseError(0.0), filtered = MovingBaseError(0.05);
  EXPECT_LT(raw, 5e-5);
  EXPECT_LT(filtered, raw * 1.05 + 1e-7) << raw;
}

TEST(InverseKinematics, RejectsBadParameters) {
  const Robot r = LoadBuiltinRobot();
  InverseKinematicsParams p;
  p.singular_region = 0.0;
  EXPECT_THROW(InverseKinematics(r.model, IkFixture::Rates(r), p), ConfigError);
  p = {};
  p.limit_margin = 0.6;
  EXPECT_THROW(InverseKinematics(r.model, IkFixture::Rates(r), p), ConfigError);
}

TEST(InverseKinematics, StepAllocatesNothing) {
  IkFixture f;
  Isometry3 goal = f.X_WD;
  goal.translation().x() += 0.1;
  f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
  testing::AllocationCounter counter;
  for (int k = 0; k < 100; ++k) f.ik.Step(f.X_WB, goal, Vector6::Zero(), kDt);
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace orbitank
