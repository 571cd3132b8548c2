// Optional base attitude control: with it the base attitude drift caused by arm motion shrinks,
// the wheel torque stays within its limits, and its work closes the energy balance.
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/plant/base_attitude_control.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

// Base attitude error angle after 3 s of a joint-space torque pattern and 6 s of rest.
double AttitudeDrift(bool control, double* residual, double* work) {
  const Robot robot = LoadBuiltinRobot();
  PlantOptions o;
  o.friction = false;
  o.base_attitude_control.enabled = control;
  o.base_attitude_control.max_torque = Vector3::Constant(2.0);
  Plant plant(robot, o);
  plant.Reset(plant.RestState(robot.q_home));
  const Matrix3 R0 = plant.data().X_WB[0].linear();
  Command cmd;
  cmd.Resize(7);
  for (int k = 0; k < 9 * 4000; ++k) {
    const double t = plant.time();
    const double drive = t < 3.0 ? 20.0 : 0.0;
    for (int j = 0; j < 7; ++j) {
      cmd.u[j] = drive * std::sin(2.0 * M_PI * 0.5 * t + j) - 40.0 * plant.state().dtheta[j];
    }
    EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk) << plant.last_error();
  }
  *residual = plant.energy().Residual();
  *work = plant.energy().base_control_work;
  return plant::RotationLog(R0.transpose() * plant.data().X_WB[0].linear()).norm();
}

TEST(BaseAttitudeControl, DrivesTheBaseBackToItsReference) {
  // Without control the base keeps the attitude offset the arm motion caused (zero momentum);
  // with it the offset is driven back (slow pole ~0.5 rad/s with the default gains).
  double res_off, work_off, res_on, work_on;
  const double drift_off = AttitudeDrift(false, &res_off, &work_off);
  const double drift_on = AttitudeDrift(true, &res_on, &work_on);
  EXPECT_GT(drift_off, 1e-3) << "the arm motion must disturb the free base";
  EXPECT_LT(drift_on, 0.2 * drift_off);
  EXPECT_EQ(work_off, 0.0);
  EXPECT_NE(work_on, 0.0);
  EXPECT_LE(std::abs(res_on), 1e-6 * std::max(1.0, std::abs(work_on)));
}

TEST(BaseAttitudeControl, TorqueLawAndSaturation) {
  BaseAttitudeControlOptions o;
  o.enabled = true;
  o.kp = 10.0;
  o.kd = 5.0;
  o.max_torque = Vector3(1.0, 1.0, 0.1);
  plant::BaseAttitudeControl c(o);
  c.Reset(Matrix3::Identity());
  bool sat = false;
  const Matrix3 R = Eigen::AngleAxisd(0.01, Vector3::UnitX()).toRotationMatrix();
  const Vector3 tau = c.Torque(R, Vector3(0.0, 0.002, 0.0), &sat);
  EXPECT_NEAR(tau.x(), -10.0 * 0.01, 1e-12);
  EXPECT_NEAR(tau.y(), -5.0 * 0.002, 1e-12);
  EXPECT_FALSE(sat);
  const Vector3 big =
      c.Torque(Eigen::AngleAxisd(0.5, Vector3::UnitZ()).toRotationMatrix(), Vector3::Zero(), &sat);
  EXPECT_TRUE(sat);
  EXPECT_DOUBLE_EQ(big.z(), -0.1);
}

}  // namespace
}  // namespace orbitank
