// Stiction: the stick/slip friction model holds a motor at rest below the breakaway torque
// and lets it go above; LuGre holds it up to a pre-sliding creep; the smooth model creeps.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/plant/plant.hpp"
#include "plant_test_robots.hpp"

namespace orbitank {
namespace {

Robot FrictionRobot(FrictionParams::Kind kind) {
  Robot r = testing::OneJointRobot(/*J=*/5.0, /*B=*/1.0, /*K=*/1e4);
  FrictionParams& f = r.drives[0].friction;
  f.kind = kind;
  f.coulomb = 4.0;
  f.stiction = 5.0;
  f.viscous = 1.0;
  f.stribeck_velocity = 0.02;
  return r;
}

// Runs `seconds` with constant u from rest; returns the motor displacement.
double Displacement(Plant& plant, double u, double seconds) {
  plant.Reset(plant.RestState(VectorX::Zero(1)));
  Command cmd;
  cmd.Resize(1);
  cmd.u[0] = u;
  const double theta0 = plant.state().theta[0];
  const int ticks = static_cast<int>(std::lround(seconds / plant.control_dt()));
  for (int k = 0; k < ticks; ++k) EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);
  return plant.state().theta[0] - theta0;
}

TEST(MotorFriction, StickSlipHoldsBelowBreakawayExactly) {
  PlantOptions options;
  options.friction_model = FrictionModel::kStickSlip;
  Plant plant(FrictionRobot(FrictionParams::Kind::kStribeck), options);
  // |u| = 4.9 < tau_s = 5: the motor must not move at all (not creep).
  EXPECT_EQ(Displacement(plant, 4.9, 1.0), 0.0);
  EXPECT_EQ(plant.state().dtheta[0], 0.0);
  // The static friction balances the load exactly.
  EXPECT_NEAR(plant.friction_torque()[0], 4.9, 1e-12);
  EXPECT_EQ(Displacement(plant, -4.9, 1.0), 0.0);
}

TEST(MotorFriction, StickSlipReleasesAboveBreakaway) {
  PlantOptions options;
  options.friction_model = FrictionModel::kStickSlip;
  Plant plant(FrictionRobot(FrictionParams::Kind::kStribeck), options);
  const double d = Displacement(plant, 5.2, 0.5);
  // Above breakaway the motor moves; it drags the link through the spring. The net torque after
  // breakaway is at least u - tau_s > 0 at first, so it must have moved visibly.
  EXPECT_GT(d, 1e-3);
  const double dn = Displacement(plant, -5.2, 0.5);
  EXPECT_LT(dn, -1e-3);
}

TEST(MotorFriction, StickSlipComesToRestAndStays) {
  PlantOptions options;
  options.friction_model = FrictionModel::kStickSlip;
  Plant plant(FrictionRobot(FrictionParams::Kind::kStribeck), options);
  Displacement(plant, 8.0, 0.2);  // break away and move
  ASSERT_GT(std::abs(plant.state().dtheta[0]), 1e-3);
  Command cmd;
  cmd.Resize(1);  // u = 0: friction stops the motor; the spring load stays below stiction
  for (int k = 0; k < 2000; ++k) ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
  ASSERT_EQ(plant.state().slip[0], 0.0);
  const double theta_rest = plant.state().theta[0];
  for (int k = 0; k < 2000; ++k) {
    ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
    if (plant.state().slip[0] != 0.0) break;
  }
  // Either still stuck at the same angle, or it broke away because the spring load exceeded
  // stiction; with this link inertia the load stays below 5 Nm.
  EXPECT_LT(std::abs(plant.joint_torque()[0]), 5.0);
  EXPECT_EQ(plant.state().theta[0], theta_rest);
  EXPECT_EQ(plant.state().dtheta[0], 0.0);
}

// Motor angle at 1, 2, 3, 4 s under a constant load u from rest.
std::vector<double> Trajectory(FrictionModel model, double u) {
  PlantOptions options;
  options.friction_model = model;
  options.substeps = 8;  // LuGre bristles are stiff: RK4 at 32 kHz (docs/plant.md)
  Plant plant(FrictionRobot(FrictionParams::Kind::kLuGre), options);
  Command cmd;
  cmd.Resize(1);
  cmd.u[0] = u;
  std::vector<double> out;
  for (int k = 1; k <= 4 * 4000; ++k) {
    EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);
    if (k % 4000 == 0) out.push_back(plant.state().theta[0]);
  }
  return out;
}

TEST(MotorFriction, LuGreHoldsBelowCoulombUpToDecayingPresliding) {
  // LuGre below the Coulomb level: bounded pre-sliding that slows down (the known LuGre drift),
  // not the steady creep of the smooth model; far above breakaway it slides.
  const std::vector<double> lugre = Trajectory(FrictionModel::kLuGre, 3.0);
  const std::vector<double> smooth = Trajectory(FrictionModel::kSmooth, 3.0);
  EXPECT_LT(std::abs(lugre[3]), 1e-3);
  EXPECT_LT(lugre[3] - lugre[2], lugre[0] / 3.0) << "pre-sliding slows down";
  EXPECT_GT(smooth[3] - smooth[2], 0.8 * smooth[0]) << "smooth model: steady creep";
  EXPECT_LT(lugre[3] - lugre[2], 0.1 * (smooth[3] - smooth[2]));
  const std::vector<double> slide = Trajectory(FrictionModel::kLuGre, 8.0);
  EXPECT_GT(slide[0], 1e-2);
}

TEST(MotorFriction, SmoothModelCreepsUnderSubBreakawayLoad) {
  // The reason the smooth model is not the default: it cannot hold.
  PlantOptions options;
  options.friction_model = FrictionModel::kSmooth;
  Plant plant(FrictionRobot(FrictionParams::Kind::kStribeck), options);
  EXPECT_GT(std::abs(Displacement(plant, 4.9, 1.0)), 1e-4);
}

TEST(MotorFriction, FrictionOffMeansNoFriction) {
  PlantOptions options;
  options.friction = false;
  Plant plant(FrictionRobot(FrictionParams::Kind::kStribeck), options);
  Displacement(plant, 1.0, 0.01);
  EXPECT_EQ(plant.friction_torque()[0], 0.0);
}

TEST(MotorFriction, RejectsStictionBelowCoulomb) {
  Robot r = FrictionRobot(FrictionParams::Kind::kStribeck);
  r.drives[0].friction.stiction = 3.0;
  EXPECT_THROW(Plant(r, PlantOptions{}), ConfigError);
}

}  // namespace
}  // namespace orbitank
