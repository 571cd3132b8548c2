// One elastic joint on a fixed base: the plant's free oscillation matches the analytic two-mass
// frequency sqrt(K (1/B + 1/J)) of eqs. (1)-(3).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbitank/plant/plant.hpp"
#include "plant_test_robots.hpp"

namespace orbitank {
namespace {

// Period from the zero crossings of the joint deflection theta - q (linear interpolation).
double MeasuredFrequency(const Robot& robot, const PlantOptions& options, double duration) {
  Plant plant(robot, options);
  PlantState s = plant.RestState(VectorX::Zero(1));
  s.theta[0] = 0.01;  // pre-deflected spring, everything at rest: zero total momentum
  plant.Reset(s);
  Command cmd;
  cmd.Resize(1);
  std::vector<double> crossings;
  double prev = s.theta[0] - s.q[0];
  double t_prev = 0.0;
  while (plant.time() < duration) {
    EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);
    const double d = plant.state().theta[0] - plant.state().q[0];
    if ((prev > 0.0) != (d > 0.0)) {
      crossings.push_back(t_prev + (plant.time() - t_prev) * prev / (prev - d));
    }
    prev = d;
    t_prev = plant.time();
  }
  EXPECT_GE(crossings.size(), 10u);
  const double half_period = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  return M_PI / half_period;
}

TEST(FlexibleJoint, TwoMassFrequencyMatchesAnalytic) {
  const double J = 0.5, B = 2.0, K = 1e4;
  const Robot robot = testing::OneJointRobot(J, B, K);
  const double omega = std::sqrt(K * (1.0 / B + 1.0 / J));  // two-mass natural frequency
  const double measured = MeasuredFrequency(robot, PlantOptions{}, 1.0);
  EXPECT_NEAR(measured / omega, 1.0, 1e-3);
}

TEST(FlexibleJoint, TwoMassFrequencyStiffWristLikeJoint) {
  // A light link on a stiff joint (like iiwa joint 7): omega h = 0.4 at 8 kHz.
  const double J = 0.004, B = 0.4, K = 1e4;
  const Robot robot = testing::OneJointRobot(J, B, K);
  const double omega = std::sqrt(K * (1.0 / B + 1.0 / J));
  const double measured = MeasuredFrequency(robot, PlantOptions{}, 0.2);
  EXPECT_NEAR(measured / omega, 1.0, 1e-3);
}

TEST(FlexibleJoint, JointTorqueIsSpringPlusDamper) {
  Robot robot = testing::OneJointRobot(0.5, 2.0, 1e4);
  robot.drives[0].joint_damping = 3.0;
  Plant plant(robot, PlantOptions{});
  PlantState s = plant.RestState(VectorX::Zero(1));
  s.theta[0] = 0.002;
  s.dtheta[0] = 0.1;
  s.v[0] = -0.05;
  plant.Reset(s);
  // (3) tau = K (theta - q) + D_j (dtheta - dq)
  EXPECT_NEAR(plant.joint_torque()[0], 1e4 * 0.002 + 3.0 * 0.15, 1e-12);
  PlantOptions no_damping;
  no_damping.joint_damping = false;
  Plant plant2(robot, no_damping);
  plant2.Reset(s);
  EXPECT_NEAR(plant2.joint_torque()[0], 1e4 * 0.002, 1e-12);
}

}  // namespace
}  // namespace orbitank
