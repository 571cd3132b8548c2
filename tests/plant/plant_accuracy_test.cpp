// Accuracy of the plant step on the excited stiff wrist mode (docs/plant.md, "Integrator"): the
// built-in floating arm with its wrist spring deflected (the ~510 Hz mode, omega h = 0.4 at
// 8 kHz, 0.11 at the default 28 kHz) and multi-sine motor torques over 2 s, against a fine
// reference (RK4 of the whole system with 64 substeps, omega h = 0.05).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

struct Outcome {
  PlantState end;
  double residual = 0.0;  // energy-ledger residual [J]
  double work = 0.0;      // actuator work [J]
};

Outcome Simulate(const Robot& robot, PlantOptions options, double seconds) {
  // Stick/slip switches cost one substep of timing per event, whatever the integrator (O(h),
  // docs/plant.md "Friction"): the mode's accuracy is measured without them.
  options.friction = false;
  Plant plant(robot, options);
  PlantState s = plant.RestState(robot.q_home);
  for (int j = 0; j < 7; ++j) s.v[6 + j] = 0.2 - 0.05 * j;
  s.dtheta = s.v.tail(7);
  s.theta[6] += 0.002;  // the wrist spring: excites the stiffest mode
  s.theta[5] -= 0.001;
  plant.Reset(s);
  Command cmd;
  cmd.Resize(7);
  const int ticks = static_cast<int>(std::lround(seconds / plant.control_dt()));
  for (int k = 0; k < ticks; ++k) {
    const double t = plant.time();
    for (int j = 0; j < 7; ++j) cmd.u[j] = 3.0 * std::sin((3.0 + j) * t) + 1.0;
    EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk) << plant.last_error();
  }
  return {plant.state(), plant.energy().Residual(), plant.energy().actuator_work};
}

double JointError(const Robot& robot, const PlantState& a, const PlantState& ref) {
  VectorX dq(robot.model.nv);
  Difference(robot.model, ref.q, a.q, dq);
  return dq.cwiseAbs().maxCoeff();
}

PlantOptions With(PlantIntegrator integrator, int substeps) {
  PlantOptions o;
  o.integrator = integrator;
  o.substeps = substeps;
  return o;
}

// The default step (PlantOptions{}: multirate, 7 substeps, docs/plant.md "Integrator") meets
// the accuracy target; so does the scenario default (plant.rate_hz 28000 at 4 kHz control).
TEST(PlantAccuracy, DefaultStepResolvesTheExcitedWristMode) {
  const Robot robot = LoadBuiltinRobot();
  const double T = 2.0;
  const PlantOptions defaults;
  ASSERT_EQ(defaults.integrator, PlantIntegrator::kMultirate);
  ASSERT_EQ(defaults.substeps, 7);
  const Outcome ref = Simulate(robot, With(PlantIntegrator::kRk4, 64), T);
  const Outcome def = Simulate(robot, defaults, T);
  const double e_def = JointError(robot, def.end, ref.end);
  std::printf("default (multirate, %d substeps): q error %.3g rad, residual %.3g J of %.3g J\n",
              defaults.substeps, e_def, def.residual, def.work);
  EXPECT_LE(e_def, 1e-5);
  // The energy ledger's residual is the integration error of the step (its flows are
  // integrated by the same stages). Measured: multirate x7 3.7e-5 J of 27.4 J of actuator work
  // (1.4e-6 relative), RK4 x8 1.9e-5 J, RK4 x2 (the former default) 1.2e-2 J, the reference
  // 6e-10 J.
  EXPECT_LT(std::abs(def.residual), 2e-6 * std::abs(def.work));
  // The case does excite the mode: RK4 at 8 kHz (the former default) misses it by far more.
  const Outcome rk4 = Simulate(robot, With(PlantIntegrator::kRk4, 2), T);
  const double e_rk4 = JointError(robot, rk4.end, ref.end);
  std::printf("rk4, 2 substeps: q error %.3g rad, residual %.3g J\n", e_rk4, rk4.residual);
  EXPECT_GT(std::abs(rk4.residual), 100.0 * std::abs(def.residual));
  EXPECT_GT(e_rk4, 1e-4);
}

// The stiff part converges at RK4's order in its substep h until the interpolation of the slow
// terms (O(H^3) globally in the period H, docs/plant.md) is reached: 4 -> 8 substeps cut the
// error ~16x; the floor stays far below the 1e-5 rad target.
TEST(PlantAccuracy, MultirateConvergesAtFourthOrderInTheSubstep) {
  const Robot robot = LoadBuiltinRobot();
  const double T = 2.0;
  const Outcome ref = Simulate(robot, With(PlantIntegrator::kRk4, 64), T);
  const double e4 =
      JointError(robot, Simulate(robot, With(PlantIntegrator::kMultirate, 4), T).end, ref.end);
  const double e8 =
      JointError(robot, Simulate(robot, With(PlantIntegrator::kMultirate, 8), T).end, ref.end);
  const double e32 =
      JointError(robot, Simulate(robot, With(PlantIntegrator::kMultirate, 32), T).end, ref.end);
  std::printf("multirate 4 / 8 / 32 substeps: q error %.3g / %.3g / %.3g rad\n", e4, e8, e32);
  EXPECT_GT(e4 / e8, 12.0);
  EXPECT_LT(e4 / e8, 30.0);
  EXPECT_LT(e32, 3e-6);  // the floor of the slow-term interpolation
  // At the same substeps the split stages match RK4 of the whole system to the floor.
  const double r8 =
      JointError(robot, Simulate(robot, With(PlantIntegrator::kRk4, 8), T).end, ref.end);
  EXPECT_NEAR(e8, r8, 3e-6);
}

}  // namespace
}  // namespace orbitank
