// The actuation stage on a PlantModel / PlantData pair: command limits and hold, the friction
// stage of eq. (1), and the stick/slip switch at the substep boundaries. Expected values come
// from the robot's YAML (limits, stiction, B, K), not from the code under test.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "../../src/plant/actuation.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

using plant::PlantData;
using plant::PlantModel;

PlantOptions StickSlipOptions() {
  PlantOptions o;
  o.friction_model = FrictionModel::kStickSlip;
  o.joint_damping = false;
  return o;
}

// A model and data at rest at q = theta = 0 (no spring load).
struct Fixture {
  Fixture() : model(LoadBuiltinRobot(), StickSlipOptions()), data(model) {
    PlantState& s = data.state;
    s.q = model.model().Neutral();
    s.v.setZero(model.nv);
    for (VectorX* x : {&s.theta, &s.dtheta, &s.friction_z, &s.slip, &s.u}) x->setZero(model.n);
  }
  PlantModel model;
  PlantData data;
};

TEST(Actuation, CommandIsSaturatedAndRateLimited) {
  Fixture f;
  const Robot& r = f.model.robot;
  Command cmd;
  cmd.Resize(7);
  cmd.u.setZero();
  cmd.u[0] = 2.0 * r.drives[0].max_motor_torque;
  // Previous tick just below the limit, by less than the rate limit allows in one tick.
  f.data.state.u[0] = r.drives[0].max_motor_torque - 0.5 * r.drives[0].max_torque_rate / 4000.0;
  plant::HoldMotorTorque(f.model, cmd, &f.data);
  EXPECT_EQ(f.data.u[0], r.drives[0].max_motor_torque);
  EXPECT_TRUE(f.data.info.torque_saturated);
  EXPECT_FALSE(f.data.info.rate_limited);
  EXPECT_EQ(f.data.state.u, f.data.u);

  f.data.info = PlantStepInfo{};
  f.data.state.u.setZero();
  cmd.u.setZero();
  const double du_max = r.drives[1].max_torque_rate / 4000.0;  // one tick at 4 kHz
  cmd.u[1] = 0.5 * du_max;
  cmd.u[2] = -3.0 * du_max;
  plant::HoldMotorTorque(f.model, cmd, &f.data);
  EXPECT_EQ(f.data.u[1], 0.5 * du_max);
  EXPECT_NEAR(f.data.u[2], -du_max, 1e-12);
  EXPECT_TRUE(f.data.info.rate_limited);
  EXPECT_FALSE(f.data.info.torque_saturated);
}

TEST(Actuation, BadCommandsAreRejectedWithAMessage) {
  Fixture f;
  Command cmd;
  cmd.Resize(3);
  EXPECT_FALSE(plant::AcceptCommand(f.model, cmd, &f.data));
  EXPECT_NE(std::string(f.data.error.data()).find("command has 3 torques"), std::string::npos);
  cmd.Resize(7);
  cmd.u.setZero();
  EXPECT_TRUE(plant::AcceptCommand(f.model, cmd, &f.data));
  cmd.u[4] = std::nan("");
  EXPECT_FALSE(plant::AcceptCommand(f.model, cmd, &f.data));
  const std::string msg(f.data.error.data());
  EXPECT_NE(msg.find("u[4]"), std::string::npos) << msg;
  EXPECT_NE(msg.find(f.model.model().joint_names[4]), std::string::npos) << msg;
}

TEST(Actuation, StuckMotorBreaksAwayAboveStictionOnly) {
  Fixture f;
  const double stiction = f.model.robot.drives[3].friction.stiction;
  ASSERT_GT(stiction, 0.0);
  f.data.u.setZero();
  f.data.u[3] = 0.99 * stiction;                                    // held
  f.data.u[5] = -1.01 * f.model.robot.drives[5].friction.stiction;  // breaks away, negative
  plant::BreakAway(f.model, 1.25e-4, &f.data);
  EXPECT_EQ(f.data.state.slip[3], 0.0);
  EXPECT_EQ(f.data.state.slip[5], -1.0);
  EXPECT_EQ(f.data.info.slip_events, 1);
}

TEST(Actuation, StuckMotorIsHeldByStaticFriction) {
  Fixture f;
  PlantData& d = f.data;
  d.u.setConstant(1.0);
  d.tau_s.setConstant(0.25);
  d.slip.setZero();
  d.stage.dtheta.setZero();
  d.stage.z.setZero();
  const double power = plant::MotorStage(f.model, &d);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(d.ddth_s[j], 0.0);  // (1) with tau_f = u - tau: no acceleration
    EXPECT_EQ(d.tauf_s[j], 0.75);
  }
  EXPECT_EQ(power, 0.0);
}

TEST(Actuation, SlippingMotorSticksAtRateReversalAndBooksItsKineticEnergy) {
  Fixture f;
  PlantState& s = f.data.state;
  const double B = f.model.robot.drives[2].motor_inertia;
  s.slip[2] = 1.0;
  s.dtheta[2] = -0.01;  // reversed
  s.slip[4] = 1.0;
  s.dtheta[4] = 0.02;  // still moving in its direction: slips on
  f.data.u.setZero();
  plant::StickOrSlip(f.model, &f.data);
  EXPECT_EQ(s.slip[2], 0.0);
  EXPECT_EQ(s.dtheta[2], 0.0);
  EXPECT_EQ(s.slip[4], 1.0);
  EXPECT_EQ(s.dtheta[4], 0.02);
  EXPECT_EQ(f.data.info.stick_events, 1);
  EXPECT_NEAR(f.data.ledger.friction_dissipation, 0.5 * B * 0.01 * 0.01, 1e-18);

  // A reversed motor under a load above stiction slips on in the new direction.
  const double K = f.model.robot.drives[2].stiffness;
  const double stiction = f.model.robot.drives[2].friction.stiction;
  s.slip[2] = 1.0;
  s.dtheta[2] = -0.01;
  s.theta[2] = -2.0 * stiction / K;  // spring pulls the motor back: load u - tau = 2 tau_s
  plant::StickOrSlip(f.model, &f.data);
  EXPECT_EQ(s.slip[2], -1.0);
  EXPECT_EQ(s.dtheta[2], -0.01);
}

}  // namespace
}  // namespace orbitank
