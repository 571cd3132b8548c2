// ControlCascade in closed loop with the plant (plant/plant.hpp) and its safety behaviour.
#include "orbitank/control/control_cascade.hpp"

#include <cmath>
#include <cstdio>
#include <random>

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
  const double os = StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFixedBaseP4_36, 3, NoFriction(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 2e-4);
}

TEST(ControlCascade, CartesianStepOvershootMatchesZeta07FloatingBaseLaw27) {
  const double expected = std::exp(-kPi * 0.7 / std::sqrt(1 - 0.49));
  double err = 0.0;
  const double os = StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFloatingBase27, 3, NoFriction(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 2e-4);
}

TEST(ControlCascade, CartesianStepWithFrictionAndObserverEveryTickModel) {
  const double expected = std::exp(-kPi * 0.7 / std::sqrt(1 - 0.49));
  double err = 0.0;
  const double os = StepOvershoot(LoadBuiltinRobot(), CartesianLaw::kFixedBaseP4_36, 1, PlantOptions(), &err);
  EXPECT_NEAR(os, expected, 0.015);
  EXPECT_LT(err, 1e-3);
}

}  // namespace
}  // namespace orbitank
