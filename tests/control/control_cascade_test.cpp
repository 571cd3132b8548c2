// ControlCascade in closed loop with the plant (plant/plant.hpp) and its safety behaviour.
#include "orbitank/control/control_cascade.hpp"

#include <cmath>
#include <cstdio>

#include <gtest/gtest.h>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;

// Fixed base without gravity: a constant external force has a static equilibrium (on the free
// floating base it accelerates the whole spacecraft).
Robot FixedBaseRobot() { return ToFixedBase(LoadBuiltinRobot(), Vector3::Zero()); }

struct Sim {
  Sim(const Robot& robot, const PlantOptions& po, const CascadeParams& cp)
      : plant(robot, po), ctrl(robot, cp) {
    plant.Reset(plant.RestState(robot.q_home));
    cmd.Resize(robot.model.njoints);
    plant.Sense(&m);
    ctrl.Activate(m);
  }
  PlantStatus Tick() { return plant.RunTick(ctrl, &m, &cmd, &status); }
  Plant plant;
  ControlCascade ctrl;
  Measurement m;
  Command cmd;
  std::uint32_t status = 0;
};

PlantOptions NoFriction() {
  PlantOptions po;
  po.friction = false;
  return po;
}

// 1 cm Cartesian step: overshoot of the designed zeta = 0.7 second-order system is
// exp(-pi zeta / sqrt(1 - zeta^2)) = 4.6 %.
double StepOvershoot(const Robot& robot, CartesianLaw law, int period, const PlantOptions& po,
                     double* final_error) {
  CascadeParams cp;
  cp.impedance.law = law;
  cp.model_update_period = period;
  Sim sim(robot, po, cp);
  const Isometry3 X0 = sim.ctrl.diagnostics().X_WT;
  CartesianReference ref;
  ref.X_WD = X0;
  ref.X_WD.translation().x() += 0.01;
  sim.ctrl.SetCartesianReference(ref);
  const int tcp = robot.model.tcp_frame;
  const double x0 = sim.plant.data().X_WF[tcp].translation().x();
  double max_dx = 0.0;
  for (int k = 0; k < 4 * 4000; ++k) {
    EXPECT_EQ(sim.Tick(), PlantStatus::kOk);
    max_dx = std::max(max_dx, sim.plant.data().X_WF[tcp].translation().x() - x0);
  }
  *final_error = (sim.plant.data().X_WF[tcp].translation() - ref.X_WD.translation()).norm();
  return max_dx / 0.01 - 1.0;
}

TEST(ControlCascade, CartesianStepOvershootMatchesZeta07FloatingBaseLaw36) {
  const double expected = std::exp(-kPi * 0.7 / std::sqrt(1 - 0.49));
  double err = 0.0;
  const double os =
      StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFixedBaseP4_36, 3, NoFriction(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 2e-4);
}

TEST(ControlCascade, CartesianStepOvershootMatchesZeta07FloatingBaseLaw27) {
  const double expected = std::exp(-kPi * 0.7 / std::sqrt(1 - 0.49));
  double err = 0.0;
  const double os =
      StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFloatingBase27, 3, NoFriction(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 2e-4);
}

TEST(ControlCascade, CartesianStepWithFrictionAndObserverEveryTickModel) {
  const double expected = std::exp(-kPi * 0.7 / std::sqrt(1 - 0.49));
  double err = 0.0;
  const double os =
      StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFixedBaseP4_36, 1, PlantOptions(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 1e-3);
}

TEST(ControlCascade, ConstantForceGivesStaticDisplacementKcInverseF) {
  const Robot robot = FixedBaseRobot();
  PlantOptions po = NoFriction();
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kRamp;
  w.start = 0.1;
  w.duration = 0.5;
  w.wrench << 4.0, 6.0, -3.0, 0.0, 0.0, 0.0;
  po.wrenches.push_back(w);
  Sim sim(robot, po, CascadeParams());
  const Isometry3 X_d = sim.ctrl.diagnostics().X_WT;
  for (int k = 0; k < 5 * 4000; ++k) ASSERT_EQ(sim.Tick(), PlantStatus::kOk);
  const CascadeDiagnostics& d = sim.ctrl.diagnostics();
  Vector6 F = Vector6::Zero();
  F.head<3>() = w.wrench.head<3>();
  // Static balance F_c = -F_ext with F_c = -A^T K_c e_x (A = I + O(e)): e_x = K_c^-1 F.
  const Vector6 e_pred = d.K_c.ldlt().solve(F);
  const Vector3 e_true =
      sim.plant.data().X_WF[robot.model.tcp_frame].translation() - X_d.translation();
  EXPECT_LT((e_true - e_pred.head<3>()).norm(), 0.02 * e_pred.head<3>().norm())
      << "true " << e_true.transpose() << " predicted " << e_pred.head<3>().transpose();
  EXPECT_LT((d.e_x.tail<3>() - e_pred.tail<3>()).norm(), 0.02 * e_pred.tail<3>().norm() + 1e-6);
  EXPECT_GT(d.tank_energy, EnergyTankParams().epsilon);
}

// Passivity on the plant (with and without the tank): passivity_plant_test.cpp.

// Fast motion (0.4 m in 1.2 s, peak 0.63 m/s) on the floating base: max TCP tracking error with
// and without Phi (operational-space Coriolis/centrifugal term of (27)/(36)).
double FastMotionTrackingError(CartesianLaw law, bool coriolis) {
  const Robot robot = LoadBuiltinRobot();
  CascadeParams cp;
  cp.impedance.law = law;
  cp.impedance.coriolis_feedforward = coriolis;
  Sim sim(robot, NoFriction(), cp);
  const Isometry3 X0 = sim.ctrl.diagnostics().X_WT;
  const Vector3 dir = Vector3(-0.6, 0.5, -0.6).normalized();
  const double L = 0.4, Tm = 1.2, dt = sim.plant.control_dt();
  const int tcp = robot.model.tcp_frame;
  CartesianReference ref = {X0, Vector6::Zero(), Vector6::Zero()};
  double worst = 0.0;
  for (int k = 0; k < static_cast<int>((Tm + 0.3) / dt); ++k) {
    const double x = std::min(1.0, k * dt / Tm), s = x * x * x * (10 - 15 * x + 6 * x * x),
                 ds = 30 * x * x * (1 - x) * (1 - x) / Tm,
                 dds = 60 * x * (1 - x) * (1 - 2 * x) / (Tm * Tm);
    ref.X_WD.translation() = X0.translation() + L * s * dir;
    ref.V_D.head<3>() = L * ds * dir;
    ref.A_D.head<3>() = L * dds * dir;
    sim.ctrl.SetCartesianReference(ref);
    EXPECT_EQ(sim.Tick(), PlantStatus::kOk);
    worst =
        std::max(worst, (sim.plant.data().X_WF[tcp].translation() - ref.X_WD.translation()).norm());
  }
  return worst;
}

TEST(ControlCascade, CoriolisTermPhiReducesTheTrackingErrorOfAFastMotion) {
  // Without Phi the velocity-product force of (20) acts as a disturbance on the impedance;
  // with it the closed loop is (33). A wrong sign would double the disturbance instead.
  for (CartesianLaw law : {CartesianLaw::kFixedBaseP4_36, CartesianLaw::kFloatingBase27}) {
    const double with_phi = FastMotionTrackingError(law, true);
    const double without = FastMotionTrackingError(law, false);
    std::printf("fast motion, law %s: max error %.3f mm with Phi, %.3f mm without\n",
                law == CartesianLaw::kFloatingBase27 ? "27" : "36", 1e3 * with_phi, 1e3 * without);
    EXPECT_LT(with_phi, 0.5 * without);
  }
}

TEST(ControlCascade, UpdateAllocatesNothingIncludingModelTicks) {
  for (CartesianLaw law : {CartesianLaw::kFixedBaseP4_36, CartesianLaw::kFloatingBase27}) {
    CascadeParams cp;
    cp.impedance.law = law;
    Sim sim(LoadBuiltinRobot(), PlantOptions(), cp);
    for (int k = 0; k < 20; ++k) sim.Tick();
    std::size_t count = 0;
    for (int k = 0; k < 30; ++k) {
      sim.plant.Sense(&sim.m);
      {
        testing::AllocationCounter counter;
        sim.ctrl.Update(sim.m, sim.plant.control_dt(), &sim.cmd);
        count += counter.count();
      }
      sim.plant.Step(sim.cmd);
    }
    EXPECT_EQ(count, 0u);
    // Position mode with a Cartesian target (IK at the model rate) as well.
    sim.ctrl.SetMode(ControlMode::kPosition);
    CartesianReference ref;
    ref.X_WD = sim.ctrl.diagnostics().X_WT;
    ref.X_WD.translation().z() += 0.01;
    sim.ctrl.SetCartesianReference(ref);
    count = 0;
    for (int k = 0; k < 30; ++k) {
      sim.plant.Sense(&sim.m);
      {
        testing::AllocationCounter counter;
        sim.ctrl.Update(sim.m, sim.plant.control_dt(), &sim.cmd);
        count += counter.count();
      }
      sim.plant.Step(sim.cmd);
    }
    EXPECT_EQ(count, 0u);
  }
}

TEST(ControlCascade, NonFiniteMeasurementGivesFiniteHoldAndRecovers) {
  Sim sim(LoadBuiltinRobot(), PlantOptions(), CascadeParams());
  for (int k = 0; k < 100; ++k) sim.Tick();
  Measurement bad = sim.m;
  sim.plant.Sense(&bad);
  bad.theta[2] = std::nan("");
  bad.tau[4] = INFINITY;
  const std::uint32_t st = sim.ctrl.Update(bad, sim.plant.control_dt(), &sim.cmd);
  EXPECT_TRUE(st & kControlBadInput);
  EXPECT_TRUE(sim.cmd.u.allFinite());
  Measurement nan_base = sim.m;
  sim.plant.Sense(&nan_base);
  nan_base.X_WB.translation().x() = std::nan("");
  EXPECT_TRUE(sim.ctrl.Update(nan_base, sim.plant.control_dt(), &sim.cmd) & kControlBadInput);
  EXPECT_TRUE(sim.cmd.u.allFinite());
  // Recovery on the next valid sample, then normal operation.
  for (int k = 0; k < 400; ++k) {
    ASSERT_EQ(sim.Tick(), PlantStatus::kOk);
    EXPECT_FALSE(sim.status & kControlBadInput);
    EXPECT_TRUE(sim.cmd.u.allFinite());
  }
}

TEST(ControlCascade, WalkingThroughAWorkspaceSingularityStaysBoundedAndFinite) {
  // Pull the TCP 0.8 m outward: the arm stretches into the elbow singularity and stays there.
  const Robot robot = FixedBaseRobot();
  Sim sim(robot, NoFriction(), CascadeParams());
  const Isometry3 X0 = sim.ctrl.diagnostics().X_WT;
  const Vector3 out =
      Vector3(X0.translation().x(), X0.translation().y(), 0.0).normalized() + Vector3(0, 0, 0.3);
  bool saw_singular = false;
  double max_u = 0.0;
  CartesianReference ref;
  ref.X_WD = X0;
  for (int k = 0; k < 4 * 4000; ++k) {
    const double s = std::min(1.0, k / (3.0 * 4000));
    ref.X_WD.translation() = X0.translation() + 0.8 * s * out.normalized();
    sim.ctrl.SetCartesianReference(ref);
    ASSERT_EQ(sim.Tick(), PlantStatus::kOk);
    ASSERT_TRUE(sim.cmd.u.allFinite());
    saw_singular = saw_singular || (sim.status & kControlSingular);
    for (int j = 0; j < 7; ++j) {
      max_u = std::max(max_u, std::abs(sim.cmd.u[j]) / robot.drives[j].max_motor_torque);
    }
    ASSERT_TRUE(sim.ctrl.diagnostics().tau_d.allFinite());
    ASSERT_LE(sim.ctrl.diagnostics().F_c.head<3>().norm(),
              CartesianImpedanceParams().max_force + 1e-9);
  }
  EXPECT_TRUE(saw_singular);
  EXPECT_LE(max_u, 1.0 + 1e-12);
}

// The reference runs L outward along `dir` (over 4 s, then held) past the reach of the arm: the
// arm stretches into the singular boundary and must come to rest there (no ringing), with the
// tank above epsilon. Returns the largest joint speed in the last second.
double RestAtTheBoundaryAfterAnUnreachableReference(const Vector3& dir, double L, double* min_T) {
  const Robot robot = FixedBaseRobot();
  Sim sim(robot, NoFriction(), CascadeParams());
  const Isometry3 X0 = sim.ctrl.diagnostics().X_WT;
  CartesianReference ref;
  ref.X_WD = X0;
  const double dt = sim.plant.control_dt();
  double max_speed_end = 0.0;
  *min_T = 1e9;
  const int steps = static_cast<int>(7.0 / dt);
  for (int k = 0; k < steps; ++k) {
    const double x = std::min(1.0, k * dt / 4.0), s = x * x * x * (10 - 15 * x + 6 * x * x);
    ref.X_WD.translation() = X0.translation() + L * s * dir;
    sim.ctrl.SetCartesianReference(ref);
    EXPECT_EQ(sim.Tick(), PlantStatus::kOk);
    if (!sim.cmd.u.allFinite()) return 1e9;
    *min_T = std::min(*min_T, sim.ctrl.diagnostics().tank_energy);
    if (k * dt > 6.0) {
      max_speed_end = std::max(max_speed_end, sim.plant.state().v.tail(7).cwiseAbs().maxCoeff());
    }
  }
  return max_speed_end;
}

TEST(ControlCascade, UnreachableReferenceComesToRestAtTheBoundaryWithoutRinging) {
  const Robot robot = FixedBaseRobot();
  for (const double L : {0.15, 0.3}) {
    double min_T = 0.0;
    const double speed = RestAtTheBoundaryAfterAnUnreachableReference(Vector3::UnitX(), L, &min_T);
    std::printf(
        "unreachable reference %.2f m along +x: max joint speed in the last second %.2e rad/s, "
        "min T %.3f J\n",
        L, speed, min_T);
    EXPECT_LT(speed, 1e-3) << "L = " << L;
    EXPECT_GE(min_T, EnergyTankParams().epsilon - 1e-9) << "L = " << L;
  }
}

TEST(ControlCascade, ModeSwitchHasNoTorqueJumpAndPositionModeTracks) {
  // Observer at 25 Hz: the 15 Hz default (chosen for the delay margin) lets joints 5/6 hunt
  // +-3e-4 rad against stick-slip in a position hold (docs/interpretation.md, "Delay").
  CascadeParams params;
  params.friction.frequency_hz = 25.0;
  Sim sim(LoadBuiltinRobot(), PlantOptions(), params);
  for (int k = 0; k < 2000; ++k) sim.Tick();
  VectorX q_d = sim.ctrl.diagnostics().q_hat;
  q_d[1] += 0.02;
  q_d[3] -= 0.02;
  sim.ctrl.SetJointReference(q_d);
  VectorX u_prev = sim.cmd.u;
  double max_jump = 0.0;
  sim.ctrl.SetMode(ControlMode::kPosition);
  for (int k = 0; k < 20; ++k) {
    sim.Tick();
    max_jump = std::max(max_jump, (sim.cmd.u - u_prev).cwiseAbs().maxCoeff());
    u_prev = sim.cmd.u;
  }
  // The reference step itself is blended in over 50 ms: per tick at most a few Nm.
  EXPECT_LT(max_jump, 2.0);
  for (int k = 0; k < 4 * 4000; ++k) sim.Tick();
  // Integrator + friction observer: the link estimate reaches the reference despite friction.
  EXPECT_LT((sim.ctrl.diagnostics().q_hat - q_d).cwiseAbs().maxCoeff(), 2e-4);
  // Back to impedance without a jump either.
  u_prev = sim.cmd.u;
  max_jump = 0.0;
  sim.ctrl.SetMode(ControlMode::kImpedance);
  for (int k = 0; k < 400; ++k) {
    sim.Tick();
    max_jump = std::max(max_jump, (sim.cmd.u - u_prev).cwiseAbs().maxCoeff());
    u_prev = sim.cmd.u;
  }
  EXPECT_LT(max_jump, 2.0);
}

TEST(ControlCascade, PositionModeCartesianTargetThroughInverseKinematics) {
  CascadeParams cp;
  cp.initial_mode = ControlMode::kPosition;
  Sim sim(LoadBuiltinRobot(), PlantOptions(), cp);
  CartesianReference ref;
  ref.X_WD = sim.ctrl.diagnostics().X_WT;
  ref.X_WD.translation() += Vector3(0.02, -0.01, 0.015);
  ref.X_WD.linear() =
      Eigen::AngleAxisd(0.05, Vector3::UnitX()).toRotationMatrix() * ref.X_WD.linear();
  sim.ctrl.SetCartesianReference(ref);
  for (int k = 0; k < 6 * 4000; ++k) ASSERT_EQ(sim.Tick(), PlantStatus::kOk);
  const CascadeDiagnostics& d = sim.ctrl.diagnostics();
  EXPECT_LT(d.position_error, 1e-3);
  EXPECT_LT(d.orientation_error, 2e-3);
}

// Bumpless switch during motion: the TCP reference moves at 2 cm/s; at mid-path the cascade
// switches impedance -> position and later back. Around each switch the per-tick torque change
// stays at the level of the motion itself and the TCP does not jump.
TEST(ControlCascade, ModeSwitchDuringMotionIsBumpless) {
  for (ControlMode first : {ControlMode::kImpedance, ControlMode::kPosition}) {
    CascadeParams cp;
    cp.initial_mode = first;
    Sim sim(LoadBuiltinRobot(), PlantOptions(), cp);
    const Isometry3 X0 = sim.ctrl.diagnostics().X_WT;
    const int tcp = sim.plant.robot().model.tcp_frame;
    const double dt = sim.plant.control_dt(), v = 0.02;
    double du_motion = 0.0, du_switch = 0.0, dp_motion = 0.0, dp_switch = 0.0;
    VectorX u_prev = sim.cmd.u;
    Vector3 p_prev = sim.plant.data().X_WF[tcp].translation();
    for (int k = 0; k < 3 * 4000; ++k) {
      const double t = k * dt;
      CartesianReference ref;
      ref.X_WD = X0;
      const double s = std::min(std::max(t - 0.2, 0.0), 2.5);  // 0.2 .. 2.7 s moving
      ref.X_WD.translation().y() += v * s;
      ref.V_D.setZero();
      if (t > 0.2 && t < 2.7) ref.V_D[1] = v;
      sim.ctrl.SetCartesianReference(ref);
      if (k == 6000)
        sim.ctrl.SetMode(first == ControlMode::kImpedance ? ControlMode::kPosition
                                                          : ControlMode::kImpedance);
      ASSERT_EQ(sim.Tick(), PlantStatus::kOk);
      const double du = (sim.cmd.u - u_prev).cwiseAbs().maxCoeff();
      const Vector3 p = sim.plant.data().X_WF[tcp].translation();
      const double dp = (p - p_prev).norm();
      if (t > 1.0 && t < 1.5) {
        du_motion = std::max(du_motion, du);
        dp_motion = std::max(dp_motion, dp);
      }
      if (t >= 1.5 && t < 1.8) {
        du_switch = std::max(du_switch, du);
        dp_switch = std::max(dp_switch, dp);
      }
      u_prev = sim.cmd.u;
      p_prev = p;
    }
    std::printf(
        "switch from %s: max |du| per tick %.4f Nm (motion %.4f), max TCP step %.3g m "
        "(motion %.3g)\n",
        first == ControlMode::kImpedance ? "impedance" : "position", du_switch, du_motion,
        dp_switch, dp_motion);
    // The position mode's own per-tick change in this motion is ~0.1 Nm; the impedance mode's
    // 0.2 mNm. A jump would be the size of the torque (several Nm).
    EXPECT_LE(du_switch, 0.5);
    EXPECT_LE(dp_switch, 2.0 * dp_motion);
    EXPECT_LT(sim.ctrl.diagnostics().position_error, 2e-3);
  }
}

TEST(ControlCascade, RejectedPositionBandwidthNamesTheReason) {
  CascadeParams cp;
  cp.position.bandwidth_hz = 15.0;
  try {
    ControlCascade c(LoadBuiltinRobot(), cp);
    FAIL() << "15 Hz accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("position_bandwidth_hz"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("unstable"), std::string::npos) << e.what();
  }
  for (double f : {1.0, 2.0, 3.0, 4.0, 5.0}) {
    cp.position.bandwidth_hz = f;
    EXPECT_NO_THROW(ControlCascade(LoadBuiltinRobot(), cp)) << f;
  }
}

TEST(ControlCascade, RejectsInvalidConfiguration) {
  const Robot robot = LoadBuiltinRobot();
  CascadeParams cp;
  cp.torque.k_T = VectorX::Ones(6);
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.impedance.gains.stiffness[2] = -1.0;
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.impedance.gains.use_explicit_K_const = true;
  cp.impedance.gains.K_const = -Matrix6::Identity();
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.model_update_period = 0;
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.impedance.nullspace.damping = -2.0;
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.tcp_frame = "no_such_frame";
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  cp = CascadeParams();
  cp.impedance.tank.epsilon = -1.0;
  EXPECT_THROW(ControlCascade(robot, cp), ConfigError);
  ControlCascade ok(robot, CascadeParams());
  EXPECT_THROW(ok.SetJointReference(VectorX::Zero(3)), ConfigError);
}

}  // namespace
}  // namespace orbitank
