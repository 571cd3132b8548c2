// Sensors: ideal by default (equal to the ground truth), seeded noise is reproducible,
// quantization rounds, delay returns the reading of delay_ticks ticks ago, and the wrist F/T
// sensor reports the external wrench in its own frame.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

PlantState Moving(const Plant& plant) {
  PlantState s = plant.RestState(plant.robot().q_home);
  s.v.tail(7).setConstant(0.1);
  s.dtheta.setConstant(0.12);
  s.theta[2] += 1e-3;
  return s;
}

TEST(Sensors, IdealByDefault) {
  Plant plant(LoadBuiltinRobot(), PlantOptions{});
  plant.Reset(Moving(plant));
  Command cmd;
  cmd.Resize(7);
  plant.Step(cmd);
  Measurement m;
  plant.Sense(&m);
  const PlantState& s = plant.state();
  EXPECT_EQ(m.t, s.t);
  EXPECT_EQ(m.theta, s.theta);
  EXPECT_EQ(m.dtheta, s.dtheta);
  EXPECT_EQ(m.tau, plant.joint_torque());
  const VectorX K = plant.robot().Stiffness();
  for (int j = 0; j < 7; ++j) {
    EXPECT_NEAR(m.tau[j], K[j] * (s.theta[j] - s.q[7 + j]), 1e-9);
    EXPECT_NEAR(m.dtau[j], K[j] * (s.dtheta[j] - s.v[6 + j]), 1e-9);
  }
  EXPECT_TRUE(m.X_WB.isApprox(plant.data().X_WB[0], 1e-15));
  EXPECT_EQ(m.V_B, s.v.head<6>());
  EXPECT_TRUE(m.has_wrench);
  EXPECT_EQ(m.F_sensor, Vector6::Zero());
}

TEST(Sensors, NoiseIsSeededAndQuantizationRounds) {
  PlantOptions o;
  o.sensors.theta.noise_stddev = 1e-4;
  o.sensors.tau.quantum = 0.5;
  o.seed = 7;
  auto run = [&](std::uint64_t seed) {
    o.seed = seed;
    Plant plant(LoadBuiltinRobot(), o);
    plant.Reset(Moving(plant));
    Command cmd;
    cmd.Resize(7);
    Measurement m;
    std::vector<double> out;
    for (int k = 0; k < 20; ++k) {
      plant.Sense(&m);
      out.push_back(m.theta[0] - plant.state().theta[0]);
      for (int j = 0; j < 7; ++j) {
        EXPECT_NEAR(std::remainder(m.tau[j], 0.5), 0.0, 1e-12);
        EXPECT_LE(std::abs(m.tau[j] - plant.joint_torque()[j]), 0.25 + 1e-12);
      }
      plant.Step(cmd);
    }
    return out;
  };
  const std::vector<double> a = run(7), b = run(7), c = run(8);
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
  double ss = 0.0;
  for (double x : a) ss += x * x;
  EXPECT_GT(std::sqrt(ss / a.size()), 2e-5);  // noise is there, of the right order
  EXPECT_LT(std::sqrt(ss / a.size()), 5e-4);
}

TEST(Sensors, DelayReturnsOldReadings) {
  PlantOptions o;
  o.sensors.delay_ticks = 3;
  Plant plant(LoadBuiltinRobot(), o);
  PlantOptions ideal_options;
  Plant ideal(LoadBuiltinRobot(), ideal_options);
  plant.Reset(Moving(plant));
  ideal.Reset(Moving(ideal));
  Command cmd;
  cmd.Resize(7);
  std::vector<VectorX> truth;
  Measurement m, mi;
  for (int k = 0; k < 10; ++k) {
    plant.Sense(&m);
    ideal.Sense(&mi);
    truth.push_back(mi.theta);
    if (k >= 3) {
      EXPECT_EQ(m.theta, truth[k - 3]) << k;
      EXPECT_NEAR(m.t, (k - 3) * plant.control_dt(), 1e-15);
    } else {
      EXPECT_EQ(m.theta, truth[0]) << k;  // the line starts filled with the initial reading
    }
    // Sensing twice in a tick gives the same reading (no extra sample).
    Measurement again;
    plant.Sense(&again);
    EXPECT_EQ(again.theta, m.theta);
    plant.Step(cmd);
    ideal.Step(cmd);
  }
}

TEST(Sensors, WristForceTorqueInSensorFrame) {
  PlantOptions o;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kStep;
  w.start = 0.0;
  w.wrench << 3.0, -2.0, 5.0, 0.1, 0.2, -0.3;
  o.wrenches.push_back(w);
  Plant plant(LoadBuiltinRobot(), o);
  Measurement m;
  plant.Sense(&m);
  const Model& model = plant.model();
  const Isometry3& X_WS = plant.data().X_WF[plant.robot().ft_sensor_frame];
  const Isometry3& X_WT = plant.data().X_WF[model.tcp_frame];
  const Vector3 f = w.wrench.head<3>();
  const Vector3 n = w.wrench.tail<3>() + (X_WT.translation() - X_WS.translation()).cross(f);
  EXPECT_TRUE(m.has_wrench);
  EXPECT_NEAR((m.F_sensor.head<3>() - X_WS.linear().transpose() * f).norm(), 0.0, 1e-12);
  EXPECT_NEAR((m.F_sensor.tail<3>() - X_WS.linear().transpose() * n).norm(), 0.0, 1e-12);
  EXPECT_EQ(plant.ExternalWrenchOnTcp(), w.wrench);
}

}  // namespace
}  // namespace orbitank
