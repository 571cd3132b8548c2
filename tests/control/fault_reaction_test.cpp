// The cascade's reaction to every injected fault kind, in closed loop with the plant: each test
// fails if the reaction is missing (a NaN reaching a torque, a spike in the command, the hold
// not entered, a failed joint still in the Jacobian, ...). docs/controllers.md#supervisor.
#include <cmath>

#include <gtest/gtest.h>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

constexpr double kDt = 2.5e-4;

Fault F(FaultKind kind, FaultChannel channel, int joint, double start, double duration) {
  Fault f;
  f.kind = kind;
  f.channel = channel;
  f.joint = joint;
  f.start = start;
  if (duration > 0.0) f.duration = duration;
  return f;
}

struct Outcome {
  bool finite = true;
  double max_du = 0.0;             // largest per-tick change of any u [Nm]
  VectorX max_du_joint;            // the same per joint [Nm]
  double max_error = 0.0;          // largest TCP error to the reference (ground truth) [m]
  double final_error = 0.0;        // at the end [m]
  double final_speed = 0.0;        // max |dq| at the end [rad/s]
  double final_motor_speed = 0.0;  // max |dtheta| at the end [rad/s]
  double reading_error = 0.0;      // max |reading used - truth| of theta [rad] + tau [Nm] / 1e3
  std::uint32_t status = 0;        // OR of all ticks
  bool held = false, degraded = false;
  double t_failed = -1.0;  // first tick with a failed joint [s]
  std::uint32_t failed = 0;
  double jacobian_column = -1.0;  // |J column| of the first failed joint after the failure
};

// The TCP moves 8 cm along y over 1.5 s from t = 0.1 s (a smooth ramp); the faults act meanwhile.
Outcome RunFaults(const std::vector<Fault>& faults, double seconds,
                  CascadeParams cp = CascadeParams{}, PlantOptions po = PlantOptions{}) {
  const Robot robot = LoadBuiltinRobot();
  Plant plant(robot, po);
  plant.SetFaults(faults);
  plant.Reset(plant.RestState(robot.q_home));
  ControlCascade ctrl(robot, cp);
  Measurement m;
  Command cmd;
  cmd.Resize(7);
  plant.Sense(&m);
  ctrl.Activate(m);
  const Isometry3 X0 = plant.data().X_WF[robot.model.tcp_frame];
  Outcome o;
  VectorX u_prev = VectorX::Zero(7);
  o.max_du_joint = VectorX::Zero(7);
  CartesianReference ref;
  ref.X_WD = X0;
  const int ticks = static_cast<int>(seconds / kDt);
  for (int k = 0; k < ticks; ++k) {
    const double t = k * kDt;
    const double s = std::clamp((t - 0.1) / 1.5, 0.0, 1.0);
    const double sm = s * s * s * (10 - 15 * s + 6 * s * s);
    ref.X_WD.translation() = X0.translation() + Vector3(0, 0.08 * sm, 0);
    ctrl.SetCartesianReference(ref);
    std::uint32_t st = 0;
    const VectorX theta = plant.state().theta, tau = plant.joint_torque();
    const Isometry3 X_WB = plant.data().X_WB[0];
    if (plant.RunTick(ctrl, &m, &cmd, &st) != PlantStatus::kOk) {
      o.finite = false;
      break;
    }
    o.status |= st;
    const Measurement& used = cp.supervisor.enabled ? ctrl.supervisor().clean() : m;
    const bool finite =
        used.theta.allFinite() && used.tau.allFinite() && used.X_WB.matrix().allFinite();
    const double re = (used.theta - theta).cwiseAbs().maxCoeff() +
                      1e-3 * (used.tau - tau).cwiseAbs().maxCoeff() +
                      (used.X_WB.translation() - X_WB.translation()).norm();
    o.reading_error = finite ? std::max(o.reading_error, re) : INFINITY;
    o.finite = o.finite && cmd.u.allFinite();
    if (k > 0) {
      o.max_du_joint = o.max_du_joint.cwiseMax((cmd.u - u_prev).cwiseAbs());
      o.max_du = o.max_du_joint.maxCoeff();
    }
    u_prev = cmd.u;
    const SupervisorState ss = ctrl.supervisor().state();
    o.held = o.held || ss == SupervisorState::kSafeHold;
    o.degraded = o.degraded || ss == SupervisorState::kDegraded;
    if (ctrl.diagnostics().failed_joints != 0 && o.t_failed < 0.0) {
      o.t_failed = t;
      o.failed = ctrl.diagnostics().failed_joints;
    }
    if (o.failed != 0) {
      const int j = __builtin_ctz(o.failed);
      o.jacobian_column = ctrl.impedance_controller().task_jacobian().col(j).norm();
    }
    const double e =
        (plant.data().X_WF[robot.model.tcp_frame].translation() - ref.X_WD.translation()).norm();
    if (t > 0.05) o.max_error = std::max(o.max_error, e);
    o.final_error = e;
  }
  o.final_speed = plant.state().v.tail(7).cwiseAbs().maxCoeff();
  o.final_motor_speed = plant.state().dtheta.cwiseAbs().maxCoeff();
  return o;
}

const Outcome& Nominal() {
  static const Outcome o = RunFaults({}, 1.0);
  return o;
}

TEST(FaultReaction, NominalRunIsQuiet) {
  const Outcome& o = Nominal();
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.status & (kControlSensorFault | kControlJointFailed | kControlSafeHold |
                        kControlDriveWeak | kControlBadInput),
            0u);
  EXPECT_FALSE(o.degraded);
  EXPECT_LT(o.max_error, 0.02);  // impedance mode with friction: ~1 cm as in the paper
}

// A short sensor fault is bridged: no hold, the task as without the fault, a smooth command,
// and the readings the cascade uses closer to the truth than without the supervisor (which holds
// on a NaN and passes anything else on). Flagged losses need only the flag honoured.
void ExpectBridged(const std::vector<Fault>& faults, std::uint32_t bits, bool compare = true,
                   double error_margin = 1e-3) {
  const Outcome& n = Nominal();
  const Outcome o = RunFaults(faults, 1.0);
  EXPECT_TRUE(o.finite);
  EXPECT_TRUE(o.degraded);
  EXPECT_FALSE(o.held);
  EXPECT_EQ(o.status & bits, bits);
  EXPECT_LT(o.max_error, n.max_error + error_margin);
  if (!compare) return;
  CascadeParams off;
  off.supervisor.enabled = false;
  const Outcome bare = RunFaults(faults, 1.0, off);
  EXPECT_LT(o.reading_error, 0.5 * bare.reading_error);
}

TEST(FaultReaction, NaNTorqueSampleIsBridged) {
  ExpectBridged({F(FaultKind::kNaN, FaultChannel::kTau, 2, 0.4, 0.05)},
                kControlBadInput | kControlSensorFault);
}

TEST(FaultReaction, FlaggedAndSilentDropoutsAreBridged) {
  Fault flagged = F(FaultKind::kDropout, FaultChannel::kTheta, 2, 0.4, 0.05);
  flagged.flag = true;
  ExpectBridged({flagged}, kControlSensorFault, false);
  // Without the flag the held angle leaves the integral of its rate.
  ExpectBridged({F(FaultKind::kDropout, FaultChannel::kTheta, 1, 0.7, 0.1)}, kControlSensorFault);
}

TEST(FaultReaction, SpikesAndANoiseBurstAreBridged) {
  Fault spikes = F(FaultKind::kSpikes, FaultChannel::kTau, 1, 0.3, 0.3);
  spikes.magnitude = 60.0;
  spikes.probability = 0.05;
  ExpectBridged({spikes}, kControlSensorFault);
  EXPECT_LT(RunFaults({spikes}, 1.0).max_du, 2.0 * Nominal().max_du + 0.5);  // no spike in u
  Fault noise = F(FaultKind::kNoise, FaultChannel::kTau, 3, 0.4, 0.02);
  noise.magnitude = 40.0;
  ExpectBridged({noise}, kControlSensorFault);
}

TEST(FaultReaction, IntermittentLossIsBridged) {
  Fault f = F(FaultKind::kIntermittent, FaultChannel::kTau, 2, 0.3, 0.3);
  f.probability = 0.3;
  f.flag = true;
  ExpectBridged({f}, kControlSensorFault, false);
}

TEST(FaultReaction, NavigationDropoutOfHalfASecondIsBridged) {
  Fault f = F(FaultKind::kDropout, FaultChannel::kNavigation, 0, 0.3, 0.5);
  f.flag = true;
  ExpectBridged({f}, kControlSensorFault, false, 2e-3);
  ExpectBridged({F(FaultKind::kNaN, FaultChannel::kNavigation, 0, 0.3, 0.05)},
                kControlSensorFault | kControlBadInput);
}

// A persistent wrong reading cannot be bridged for ever: the latched hold brings the arm to rest.
// The hold damps the motors, which then stick; the links keep a lightly damped elastic swing
// against them (link_speed: its bound, larger after a load pulse).
void ExpectHold(const Outcome& o, double link_speed = 0.03) {
  EXPECT_TRUE(o.finite);
  EXPECT_TRUE(o.held);
  EXPECT_TRUE(o.status & kControlSafeHold);
  EXPECT_LT(o.final_motor_speed, 1e-3);
  EXPECT_LT(o.final_speed, link_speed);
}

TEST(FaultReaction, TorqueBiasStepLeadsToTheHold) {
  Fault f = F(FaultKind::kBias, FaultChannel::kTau, 2, 0.4, 0.0);
  f.magnitude = 20.0;
  ExpectHold(RunFaults({f}, 1.6));
}

TEST(FaultReaction, StuckEncoderLeadsToTheHold) {
  ExpectHold(RunFaults({F(FaultKind::kStuck, FaultChannel::kTheta, 1, 0.6, 0.0)}, 1.8));
}

// 30 N on the TCP, ramped in over 0.5 s from t = 0.3 s: tens of Nm on the shoulder.
PlantOptions Loaded(WrenchProfile kind = WrenchProfile::kRamp) {
  PlantOptions po;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = kind;
  w.start = 0.3;
  w.duration = 0.5;
  w.wrench << 0, 0, 30, 0, 0, 0;
  po.wrenches.push_back(w);
  return po;
}

TEST(FaultReaction, SaturatedTorqueSensorLeadsToTheHold) {
  Fault f = F(FaultKind::kSaturation, FaultChannel::kTau, 2, 0.0, 0.0);
  f.magnitude = 2.0;
  // A 0.5 s load pulse: the hold damps, it cannot resist a lasting load.
  ExpectHold(RunFaults({f}, 3.0, CascadeParams{}, Loaded(WrenchProfile::kPulse)), 0.1);
  EXPECT_FALSE(RunFaults({}, 2.0, CascadeParams{}, Loaded(WrenchProfile::kPulse)).held);
}

TEST(FaultReaction, ExtraDelayOnAnEncoderIsDetected) {
  Fault f = F(FaultKind::kDelay, FaultChannel::kTheta, 1, 0.6, 0.3);
  f.delay_ticks = 200;  // 50 ms
  const Outcome o = RunFaults({f}, 1.2);
  EXPECT_TRUE(o.finite);
  EXPECT_TRUE(o.status & kControlSensorFault);
}

TEST(FaultReaction, SaturatedWristSensorIsReported) {
  PlantOptions po;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kRamp;
  w.start = 0.1;
  w.duration = 0.5;
  w.wrench << 0, 0, 10, 0, 0, 0;
  po.wrenches.push_back(w);
  Fault f = F(FaultKind::kSaturation, FaultChannel::kWrench, 0, 0.0, 0.0);
  f.magnitude = 3.0;
  const Outcome o = RunFaults({f}, 0.8, CascadeParams{}, po);
  EXPECT_TRUE(o.status & kControlSensorFault);
  EXPECT_TRUE(o.degraded);
  const Outcome clean = RunFaults({}, 0.8, CascadeParams{}, po);
  EXPECT_FALSE(clean.status & kControlSensorFault);
}

TEST(FaultReaction, LockedJointIsDetectedAndLeavesTheTask) {
  const Outcome o = RunFaults({F(FaultKind::kLock, FaultChannel::kTau, 3, 0.6, 0.0)}, 2.0);
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.failed, 1u << 2);
  // Detected once the load on the stopped motor exceeds 1.5 x its stiction: in impedance mode
  // the remaining joints take over the task meanwhile, so that takes ~0.5 s here.
  EXPECT_GT(o.t_failed, 0.6);
  EXPECT_LT(o.t_failed, 1.2) << "detection time";
  EXPECT_EQ(o.jacobian_column, 0.0);
  EXPECT_FALSE(o.held);
  EXPECT_LT(o.final_error, 5e-3);
}

// Position mode: the IK, the position integrator and its feed-forward switch to 6 joints. The
// healthy joints must not get a torque pulse at the switch (was: 16 Nm per tick on joint 1 for a
// lock of joint 3: the IK rate differenced across the switch as an acceleration, and the
// integrator preloaded before this tick's IK step, with the link instead of the motor state).
TEST(FaultReaction, PositionModeReconfigurationSparesTheHealthyJoints) {
  CascadeParams cp;
  cp.initial_mode = ControlMode::kPosition;
  const Outcome nominal = RunFaults({}, 2.0, cp);
  const Outcome o = RunFaults({F(FaultKind::kLock, FaultChannel::kTau, 3, 0.6, 0.0)}, 2.0, cp);
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.failed, 1u << 2);
  EXPECT_LT(o.t_failed, 0.7) << "detection time";
  EXPECT_FALSE(o.held);
  EXPECT_LT(o.max_error, nominal.max_error + 1e-3);  // nominal 4.9 mm (the start transient)
  double healthy = 0.0;
  for (int j = 0; j < 7; ++j) {
    if (j != 2) healthy = std::max(healthy, o.max_du_joint[j]);
  }
  // Measured 0.37 Nm (nominal 0.24 Nm); without the fix 16.4 Nm.
  EXPECT_LT(healthy, 2.0) << "nominal " << nominal.max_du;
}

// Impedance mode: the law with one joint fewer takes over along reconfigure_blend_time, so the
// healthy joints' commands do not step at the switch (in one tick: 2.0 Nm on joint 1 in
// faults/lock3_impedance, 22x the normal per-tick change).
TEST(FaultReaction, ImpedanceModeReconfigurationIsBumpless) {
  auto healthy_jump = [](const CascadeParams& cp) {
    const Outcome o = RunFaults({F(FaultKind::kLock, FaultChannel::kTau, 3, 0.6, 0.0)}, 2.0, cp);
    EXPECT_TRUE(o.finite);
    EXPECT_EQ(o.failed, 1u << 2);
    EXPECT_FALSE(o.held);
    EXPECT_LT(o.final_error, 5e-3);
    double healthy = 0.0;
    for (int j = 0; j < 7; ++j) {
      if (j != 2) healthy = std::max(healthy, o.max_du_joint[j]);
    }
    return healthy;
  };
  CascadeParams step;
  step.reconfigure_blend_time = 0.0;
  const double blended = healthy_jump(CascadeParams{}), stepped = healthy_jump(step);
  double nominal = 0.0;
  for (int j = 0; j < 7; ++j) {
    if (j != 2) nominal = std::max(nominal, Nominal().max_du_joint[j]);
  }
  // Largest per-tick change of a healthy joint over the run, measured: 0.19 Nm blended, 1.82 Nm
  // switched in one tick (fault-free run: 0.13 Nm).
  EXPECT_GT(stepped, 4.0 * nominal) << "the switch in one tick is not a step any more";
  EXPECT_LT(blended, 2.0 * nominal) << "stepped " << stepped;
}

TEST(FaultReaction, LimpJointIsDetected) {
  const Outcome o = RunFaults({F(FaultKind::kLimp, FaultChannel::kTau, 2, 0.6, 0.0)}, 2.0);
  EXPECT_TRUE(o.finite);
  EXPECT_EQ(o.failed, 1u << 1);
  EXPECT_EQ(o.jacobian_column, 0.0);
  // Its motor sticks by its own friction: detected as at rest under load, like a brake. With the
  // hold reaction the arm is stopped instead.
  CascadeParams hold;
  hold.supervisor.failure_reaction = FailureReaction::kHold;
  const Outcome h = RunFaults({F(FaultKind::kLimp, FaultChannel::kTau, 2, 0.6, 0.0)}, 2.5, hold);
  ExpectHold(h, 0.05);
  EXPECT_LT(h.t_failed, 1.2);
}

TEST(FaultReaction, WeakDrivesAreReported) {
  // Under load: the drive delivers a part of its command (reported weak, or failed when its
  // motor stalls under the load).
  Fault scale = F(FaultKind::kTorqueScale, FaultChannel::kTau, 2, 0.3, 0.0);
  scale.magnitude = 0.3;
  EXPECT_TRUE(RunFaults({scale}, 1.5, CascadeParams{}, Loaded()).status &
              (kControlDriveWeak | kControlJointFailed));
  Fault limit = F(FaultKind::kTorqueLimit, FaultChannel::kTau, 2, 0.3, 0.0);
  limit.magnitude = 3.0;
  EXPECT_TRUE(RunFaults({limit}, 1.5, CascadeParams{}, Loaded()).status &
              (kControlDriveWeak | kControlJointFailed));
  EXPECT_FALSE(RunFaults({}, 1.5, CascadeParams{}, Loaded()).status &
               (kControlDriveWeak | kControlJointFailed));
}

TEST(FaultReaction, DeclaredFailureIsTakenAtOnce) {
  const Robot robot = LoadBuiltinRobot();
  Plant plant(robot, PlantOptions{});
  ControlCascade ctrl(robot, CascadeParams{});
  Measurement m;
  Command cmd;
  cmd.Resize(7);
  plant.Sense(&m);
  ctrl.Activate(m);
  for (int k = 0; k < 10; ++k) plant.RunTick(ctrl, &m, &cmd);
  ctrl.DeclareJointFailure(4, JointFailure::kLocked);
  plant.RunTick(ctrl, &m, &cmd);
  EXPECT_EQ(ctrl.diagnostics().failed_joints, 1u << 4);
  EXPECT_EQ(ctrl.impedance_controller().task_jacobian().col(4).norm(), 0.0);
  EXPECT_EQ(cmd.u[4], 0.0);
}

TEST(FaultReaction, UpdateAllocatesNothingWithFaultsActive) {
  const Robot robot = LoadBuiltinRobot();
  Plant plant(robot, PlantOptions{});
  Fault nav = F(FaultKind::kDropout, FaultChannel::kNavigation, 0, 0.0, 0.0);
  nav.flag = true;
  plant.SetFaults({F(FaultKind::kNaN, FaultChannel::kTau, 2, 0.0, 0.0), nav,
                   F(FaultKind::kLock, FaultChannel::kTau, 3, 0.0, 0.0)});
  ControlCascade ctrl(robot, CascadeParams{});
  Measurement m;
  Command cmd;
  cmd.Resize(7);
  plant.Sense(&m);
  ctrl.Activate(m);
  ctrl.DeclareJointFailure(5, JointFailure::kLimp);
  std::size_t count = 0;
  for (int k = 0; k < 60; ++k) {
    plant.Sense(&m);
    {
      testing::AllocationCounter counter;
      ctrl.Update(m, kDt, &cmd);
      count += counter.count();
    }
    plant.Step(cmd);
  }
  EXPECT_EQ(count, 0u);
  EXPECT_TRUE(ctrl.supervisor().failed()[5]);
}

}  // namespace
}  // namespace orbitank
