// Online changes of the cascade (timed events, docs/scenarios.md#events): the stiffness ramp of
// the gain scheduler reaches the new K_d exactly at the Lambda it was fixed at, stays SPD and
// moves monotonically along the C^1 ramp; the null-space gains ramp; ApplyChange allocates
// nothing; the cascade refuses what it cannot apply.
#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/control/impedance_gains.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

Matrix6 TestLambda(Matrix6* sqrt_L) {
  Matrix6 G;
  for (int i = 0; i < 36; ++i) G(i) = std::sin(0.9 * i + 0.2);
  const Matrix6 L = G * G.transpose() + 2 * Matrix6::Identity();
  *sqrt_L = Eigen::SelfAdjointEigenSolver<Matrix6>(L).operatorSqrt();
  return L;
}

double MinEig(const Matrix6& A) {
  return Eigen::SelfAdjointEigenSolver<Matrix6>(A).eigenvalues().minCoeff();
}

class GainRamp : public ::testing::TestWithParam<ImpedanceGainMode> {};

TEST_P(GainRamp, ReachesTheNewStiffnessAlongASmoothSpdRamp) {
  Matrix6 Ls;
  const Matrix6 L = TestLambda(&Ls);
  ImpedanceGainParams p;
  p.mode = GetParam();
  ImpedanceGainScheduler g(p);
  ASSERT_TRUE(g.Activate(L));
  const Matrix6 K_old = g.gains().K_c, K_const = g.K_c_const();
  const Vector6 K_new = (Vector6() << 1600, 1200, 900, 400, 300, 250).finished();
  const Vector6 xi_new = Vector6::Constant(1.0);
  const double dt = 2.5e-4, ramp = 0.1;
  ASSERT_TRUE(g.Retarget(K_new, xi_new, L, Ls, ramp));
  EXPECT_LT((g.gains().K_c - K_old).norm(), 1e-9 * K_old.norm()) << "no step at the change";
  double prev_dist = (g.gains().K_c - K_old).norm(), max_step = 0.0;
  Matrix6 K_prev = g.gains().K_c;
  const int ticks = static_cast<int>(std::lround(ramp / dt));
  for (int k = 0; k < ticks; ++k) {
    g.Advance(dt);
    if (k % 3 == 0) g.Update(L, Ls);  // the model rate
    const Matrix6& K = g.gains().K_c;
    EXPECT_GT(MinEig(K), 0.0);
    EXPECT_GT(MinEig(g.gains().D_c), 0.0);
    const double dist = (K - K_old).norm();
    EXPECT_GE(dist, prev_dist - 1e-9);  // monotone away from the old gains
    prev_dist = dist;
    max_step = std::max(max_step, (K - K_prev).norm());
    K_prev = K;
  }
  g.Update(L, Ls);
  EXPECT_FALSE(g.ramping());
  // The largest per-tick step of the C^1 ramp is pi/2 x the mean one (no staircase at the
  // model rate).
  const double mean_step = (g.gains().K_c - K_old).norm() / ticks;
  EXPECT_LT(max_step, 1.6 * mean_step);
  if (p.mode != ImpedanceGainMode::kLiteral) {  // K_d exactly at the Lambda of the change
    const Matrix6 K_d = K_new.asDiagonal();
    EXPECT_LT((g.gains().K_c - K_d).norm(), 1e-8 * K_d.norm());
  } else {  // literal: K_c = Lambda^1/2 K_w^2 Lambda^1/2
    const Matrix6 K_lit = Ls * Matrix6(K_new.asDiagonal()) * Ls;
    EXPECT_LT((g.gains().K_c - K_lit).norm(), 1e-8 * K_lit.norm());
  }
  // The tank's constant spring is kept: V1 of (38) does not jump; the change is paid as
  // variable stiffness.
  EXPECT_EQ(g.K_c_const(), K_const);
  // A re-activation keeps the new values.
  ASSERT_TRUE(g.Activate(L));
  if (p.mode == ImpedanceGainMode::kNominal) {
    EXPECT_LT((g.gains().K_c - Matrix6(K_new.asDiagonal())).norm(), 1e-8 * K_new.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(AllModes, GainRamp,
                         ::testing::Values(ImpedanceGainMode::kNominal,
                                           ImpedanceGainMode::kConstant,
                                           ImpedanceGainMode::kLiteral));

TEST(GainRamp, RefusesInvalidValuesAndKeepsTheGains) {
  Matrix6 Ls;
  const Matrix6 L = TestLambda(&Ls);
  ImpedanceGainScheduler g{ImpedanceGainParams()};
  ASSERT_TRUE(g.Activate(L));
  const Matrix6 K = g.gains().K_c;
  Vector6 bad = Vector6::Constant(500);
  bad[2] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(g.Retarget(bad, Vector6::Constant(0.7), L, Ls, 0.1));
  bad[2] = -1.0;
  EXPECT_FALSE(g.Retarget(bad, Vector6::Constant(0.7), L, Ls, 0.1));
  EXPECT_FALSE(g.Retarget(Vector6::Constant(500), Vector6::Zero(), L, Ls, 0.1));
  EXPECT_FALSE(g.ramping());
  g.Update(L, Ls);
  EXPECT_LT((g.gains().K_c - K).norm(), 1e-12 * K.norm());
}

TEST(NullspaceRamp, MovesTheGainsSmoothlyToTheirNewValues) {
  NullspaceTask ns(7, NullspaceParams());
  ASSERT_TRUE(ns.Retarget(30.0, 8.0, 0.1));
  EXPECT_DOUBLE_EQ(ns.stiffness(), 10.0);            // no step at the change
  for (int k = 0; k < 200; ++k) ns.Advance(2.5e-4);  // half the ramp: s(1/2) = 1/2
  EXPECT_NEAR(ns.stiffness(), 20.0, 1e-9);
  EXPECT_NEAR(ns.damping(), 6.0, 1e-9);
  for (int k = 0; k < 300; ++k) ns.Advance(2.5e-4);
  EXPECT_DOUBLE_EQ(ns.stiffness(), 30.0);
  EXPECT_DOUBLE_EQ(ns.damping(), 8.0);
  EXPECT_FALSE(ns.Retarget(-1.0, 8.0, 0.1));
  EXPECT_FALSE(ns.Retarget(std::numeric_limits<double>::quiet_NaN(), 8.0, 0.1));
}

TEST(CascadeChange, ChangeProblemNamesWhatItRefuses) {
  const Robot robot = LoadBuiltinRobot();
  const ControlCascade ctrl(robot);
  ControllerChange c;
  c.set_stiffness = true;
  c.stiffness = Vector6::Constant(1000);
  EXPECT_EQ(ctrl.ChangeProblem(c), "");
  c.stiffness[4] = -3.0;
  EXPECT_NE(ctrl.ChangeProblem(c).find("stiffness"), std::string::npos) << ctrl.ChangeProblem(c);
  c.stiffness[4] = 300.0;
  c.ramp_time = 0.0;
  EXPECT_NE(ctrl.ChangeProblem(c).find("ramp_time"), std::string::npos);
}

TEST(CascadeChange, ApplyChangeAndTheUpdatesDuringTheRampAllocateNothing) {
  const Robot robot = LoadBuiltinRobot();
  Plant plant(robot, PlantOptions());
  plant.Reset(plant.RestState(robot.q_home));
  ControlCascade ctrl(robot);
  Measurement m;
  Command cmd;
  cmd.Resize(robot.model.njoints);
  plant.Sense(&m);
  ctrl.Activate(m);
  ControllerChange gains, tank_off, mode;
  gains.set_stiffness = gains.set_damping = gains.set_nullspace = true;
  gains.stiffness = Vector6::Constant(900);
  gains.damping_ratio = Vector6::Constant(0.9);
  gains.nullspace_stiffness = 20.0;
  gains.nullspace_damping = -1.0;  // keep
  gains.ramp_time = 0.01;
  tank_off.tank = TankRequest::kOff;
  mode.mode = ModeRequest::kPosition;
  std::size_t count = 0;
  for (int k = 0; k < 120; ++k) {
    plant.Sense(&m);
    {
      testing::AllocationCounter counter;
      if (k == 5) ctrl.ApplyChange(gains);
      if (k == 60) ctrl.ApplyChange(tank_off);
      if (k == 90) ctrl.ApplyChange(mode);
      ctrl.Update(m, plant.control_dt(), &cmd);
      count += counter.count();
    }
    ASSERT_TRUE(cmd.u.allFinite());
    plant.Step(cmd);
  }
  EXPECT_EQ(count, 0u);
  EXPECT_EQ(ctrl.impedance_controller().gains().params().stiffness, gains.stiffness);
  EXPECT_FALSE(ctrl.impedance_controller().tank_port().enabled());
  EXPECT_EQ(ctrl.mode(), ControlMode::kPosition);
}

}  // namespace
}  // namespace orbitank
