// The plant's stiffest elastic mode and the RK4 step chosen from it (issue 10, item 8).
#include <gtest/gtest.h>

#include <cmath>

#include "orbitank/plant/modal_frequency.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

TEST(ModalFrequency, BuiltinArmWristModeIsResolvedOnlyCoarselyAt8kHz) {
  const Robot robot = LoadBuiltinRobot();
  const double w = StiffestModalFrequency(robot, robot.q_home);
  // Rayleigh quotient of a motor moving alone: omega_max^2 >= K_i / B_i for every joint.
  const VectorX K = robot.Stiffness(), B = robot.MotorInertia();
  for (int i = 0; i < K.size(); ++i) EXPECT_GE(w * w, K[i] / B[i] * (1.0 - 1e-12)) << i;
  // The wrist mode measured independently (issue 10): about 510 Hz, omega h = 0.4 at 8 kHz.
  EXPECT_NEAR(w / (2.0 * M_PI), 510.0, 60.0);
  EXPECT_NEAR(w / 8000.0, 0.4, 0.05);
}

TEST(ModalFrequency, StifferJointsRaiseTheFrequencyAsTheSquareRoot) {
  Robot robot = LoadBuiltinRobot();
  const double w1 = StiffestModalFrequency(robot, robot.q_home);
  for (auto& d : robot.drives) d.stiffness *= 4.0;
  EXPECT_NEAR(StiffestModalFrequency(robot, robot.q_home), 2.0 * w1, 1e-6 * w1);
}

TEST(ModalFrequency, SubstepsKeepOmegaHInRange) {
  EXPECT_EQ(SubstepsFor(3200.0, 4000.0, 0.25, 2), 4);  // 3200 / 16000 = 0.2
  EXPECT_EQ(SubstepsFor(3200.0, 4000.0, 0.5, 2), 2);   // the minimum holds
  EXPECT_EQ(SubstepsFor(4000.0, 4000.0, 0.25, 1), 4);  // exactly 0.25
}

}  // namespace
}  // namespace orbitank
