// Failure handling and actuator limits: a non-finite or diverging state stops the run with a
// clear message and keeps the last finite state; bad commands are rejected; saturation and
// rate limits clip the applied torque.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "plant_test_robots.hpp"

namespace orbitank {
namespace {

TEST(PlantFailure, NonFiniteStateStopsAndKeepsLastState) {
  PlantOptions options;
  options.torque_saturation = false;
  options.torque_rate_limit = false;
  options.max_speed = std::numeric_limits<double>::infinity();
  options.max_deflection = std::numeric_limits<double>::infinity();
  Plant plant(testing::OneJointRobot(0.5, 0.1, 1e4), options);
  Command cmd;
  cmd.Resize(1);
  for (int k = 0; k < 10; ++k) ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
  const PlantState before = plant.state();
  cmd.u[0] = std::numeric_limits<double>::max();  // finite, but u / B overflows
  PlantStatus st = PlantStatus::kOk;
  for (int k = 0; k < 10 && st == PlantStatus::kOk; ++k) st = plant.Step(cmd);
  EXPECT_EQ(st, PlantStatus::kNonFinite);
  EXPECT_NE(std::string(plant.last_error()).find("non-finite"), std::string::npos)
      << plant.last_error();
  EXPECT_TRUE(plant.state().theta.allFinite());
  EXPECT_TRUE(plant.state().dtheta.allFinite());
  EXPECT_GE(plant.time(), before.t);
  // Stopped until Reset.
  cmd.u[0] = 0.0;
  EXPECT_EQ(plant.Step(cmd), PlantStatus::kStopped);
  EXPECT_EQ(plant.status(), PlantStatus::kNonFinite);
  plant.Reset(plant.RestState(VectorX::Zero(1)));
  EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);
  EXPECT_TRUE(plant.last_error().empty());
}

TEST(PlantFailure, DivergenceStopsWithMessage) {
  PlantOptions options;
  options.torque_saturation = false;
  options.torque_rate_limit = false;
  options.max_speed = 50.0;
  Plant plant(testing::OneJointRobot(0.5, 1.0, 1e4), options);
  Command cmd;
  cmd.Resize(1);
  cmd.u[0] = 1e4;
  PlantStatus st = PlantStatus::kOk;
  double t_ok = 0.0;
  for (int k = 0; k < 100000 && st == PlantStatus::kOk; ++k) {
    t_ok = plant.time();
    st = plant.Step(cmd);
  }
  ASSERT_EQ(st, PlantStatus::kDiverged);
  EXPECT_NE(std::string(plant.last_error()).find("max_speed"), std::string::npos);
  EXPECT_DOUBLE_EQ(plant.time(), t_ok);  // state kept at the last good tick
  EXPECT_LE(std::abs(plant.state().dtheta[0]), 50.0);
}

TEST(PlantFailure, BadCommandRejected) {
  Plant plant(testing::OneJointRobot(0.5, 1.0, 1e4), PlantOptions{});
  Command cmd;
  cmd.Resize(2);
  EXPECT_EQ(plant.Step(cmd), PlantStatus::kBadCommand);
  cmd.Resize(1);
  cmd.u[0] = std::nan("");
  EXPECT_EQ(plant.Step(cmd), PlantStatus::kBadCommand);
  EXPECT_NE(std::string(plant.last_error()).find("not finite"), std::string::npos);
  EXPECT_EQ(plant.time(), 0.0);
  cmd.u[0] = 1.0;
  EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);  // a rejected command does not stop the run
}

TEST(PlantLimits, TorqueSaturationAndRateLimit) {
  Robot robot = testing::OneJointRobot(0.5, 1.0, 1e4);
  robot.drives[0].max_motor_torque = 10.0;
  robot.drives[0].max_torque_rate = 8000.0;  // 2 Nm per 0.25 ms tick
  Plant plant(robot, PlantOptions{});
  Command cmd;
  cmd.Resize(1);
  cmd.u[0] = 100.0;
  plant.Step(cmd);
  EXPECT_DOUBLE_EQ(plant.applied_torque()[0], 2.0);
  EXPECT_TRUE(plant.step_info().rate_limited);
  EXPECT_TRUE(plant.step_info().torque_saturated);
  for (int k = 0; k < 10; ++k) plant.Step(cmd);
  EXPECT_DOUBLE_EQ(plant.applied_torque()[0], 10.0);
  cmd.u[0] = -100.0;
  plant.Step(cmd);
  EXPECT_DOUBLE_EQ(plant.applied_torque()[0], 8.0);
  // Limits off: the command passes through.
  PlantOptions off;
  off.torque_saturation = false;
  off.torque_rate_limit = false;
  Plant free_plant(robot, off);
  cmd.u[0] = 100.0;
  free_plant.Step(cmd);
  EXPECT_DOUBLE_EQ(free_plant.applied_torque()[0], 100.0);
  EXPECT_FALSE(free_plant.step_info().torque_saturated);
}

TEST(PlantConfig, RejectsBadOptions) {
  const Robot robot = testing::OneJointRobot(0.5, 1.0, 1e4);
  PlantOptions o;
  o.control_rate = 0.0;
  EXPECT_THROW(Plant(robot, o), ConfigError);
  o = PlantOptions{};
  o.substeps = 0;
  EXPECT_THROW(Plant(robot, o), ConfigError);
  o = PlantOptions{};
  o.base_attitude_control.enabled = true;  // fixed base
  EXPECT_THROW(Plant(robot, o), ConfigError);
  o = PlantOptions{};
  o.target.enabled = true;
  o.target.frame = "tcp";
  o.target.mass = -1.0;
  EXPECT_THROW(Plant(robot, o), ConfigError);
  o = PlantOptions{};
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kRamp;
  w.duration = 0.0;
  o.wrenches.push_back(w);
  EXPECT_THROW(Plant(robot, o), ConfigError);
  Plant plant(robot, PlantOptions{});
  PlantState bad = plant.RestState(VectorX::Zero(1));
  bad.q.resize(3);
  EXPECT_THROW(plant.Reset(bad), ConfigError);
  EXPECT_THROW(plant.RestState(VectorX::Zero(2)), ConfigError);
}

TEST(PlantPerturbation, ScalesThePlantParameters) {
  const Robot robot = testing::OneJointRobot(0.5, 1.0, 1e4);
  PlantOptions o;
  o.perturbation.stiffness_scale = 1.1;
  o.perturbation.motor_inertia_scale = 0.9;
  o.perturbation.link_mass_scale = 1.2;
  Plant plant(robot, o);
  EXPECT_DOUBLE_EQ(plant.robot().drives[0].stiffness, 1.1e4);
  EXPECT_DOUBLE_EQ(plant.robot().drives[0].motor_inertia, 0.9);
  EXPECT_DOUBLE_EQ(plant.model().inertia[1].inertia_com(2, 2), 1.2 * 0.5);
  EXPECT_DOUBLE_EQ(plant.model().inertia[0].mass, 10.0);  // base scale 1
}

}  // namespace
}  // namespace orbitank
