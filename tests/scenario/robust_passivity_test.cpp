// Issue 10's robustness targets, run through the scenario runner as a user would: gravity on the
// fixed-base ground test, measurement delay, navigation noise at standstill and a light base.
// Each test fails on the behaviour before its fix (numbers of the old code in the comments).
#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

RunResult RunYaml(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  const std::vector<Scenario> s = LoadScenarioString(yaml, "robust.yaml", "", sets);
  EXPECT_EQ(s.size(), 1u);
  return RunScenario(s.front());
}

// Fixed base with gravity, hold: without compensation the TCP sagged 94 mm and the storage
// margin was -7.5 J; with g(q_hat) it holds within 0.5 mm and the tank is untouched.
TEST(GravityCompensation, FixedBaseHoldDoesNotSagInBothLaws) {
  for (const char* law : {"p4", "full"}) {
    const RunResult r = RunYaml("name: fixed_hold\nduration: 2.0\nmodel: {base: fixed}\n"
                            "trajectory: {kind: hold}\n",
                            {std::string("controller.law=") + law});
    ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
    EXPECT_LE(r.metrics.max_position_error, 0.5e-3) << law;
    EXPECT_NEAR(r.metrics.min_tank_energy, 2.0, 1e-3) << law;
    EXPECT_NEAR(r.metrics.final_tank_energy, 2.0, 1e-3) << law;
    EXPECT_GE(r.metrics.passivity_margin, -1e-3) << law;
    // The true book with the gravity compensation's storage (docs/interpretation.md).
    EXPECT_GE(r.passivity.true_energy, -1e-3) << law;
  }
}

// Navigation and sensor noise of the robustness runs, 60 s hold: the old bookkeeping paired each
// held force with its own pose noise and drained T from 2 J to 0 in 30 s (deficit set).
TEST(TankBookkeeping, NoiseAtStandstillCostsLessThanOnePercent) {
  const Scenario heavy_soft =
      LoadBuiltinScenario("robustness", {"duration=60", "trajectory.kind=hold"}).front();
  ASSERT_EQ(heavy_soft.full_name(), "robustness/heavy_soft");
  const RunResult r = RunScenario(heavy_soft);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GE(r.metrics.min_tank_energy, 0.99 * 2.0);
  EXPECT_GE(r.metrics.final_tank_energy, 0.99 * 2.0);
  EXPECT_LE(r.metrics.final_tank_energy, 2.0 + 0.01);  // and no false filling either
  EXPECT_GE(r.metrics.passivity_margin, -0.005);
  EXPECT_GE(r.passivity.true_energy, -0.005);  // and against the true energy (measured -0.0000)
}

// A 40 kg base (the base body, bus + mount), law (27), 5 cm step: with the absolute floor 1e-2 1/kg
// of J M^-1 J^T the real apparent mass (47-130 kg) was clamped, the singular flag was set for
// 8059 of 12001 ticks and the TCP stopped short (no 2 % settling). With the floor relative to the
// robot's own scale (task_inertia.hpp) it settles (measured 6.2 %, 2.02 s) and is never singular.
TEST(LightBase, Law27SettlesAFiveCentimetreStepWithoutTheSingularFlag) {
  const RunResult r = RunYaml(
      "name: light\nduration: 3.0\nmodel: {base_mass: 40}\n"
      "trajectory: {kind: step, start: 0.2, position: [0.05, 0, 0]}\n"
      "controller: {law: full, model_divider: 3, observer_kind: p}\n");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_EQ(r.status_counts.singular, 0);
  EXPECT_LE(r.metrics.settling_time, 2.5);  // NaN (never settled) fails too
  EXPECT_LE(r.metrics.overshoot, 0.10);
  EXPECT_LE(r.metrics.final_position_error, 1e-3);
  // The recoil is real: the light base turns about 11x more than the 800 kg one (0.18 deg).
  EXPECT_GT(r.metrics.base_attitude_drift, 1.5 * M_PI / 180.0);
}

}  // namespace
}  // namespace orbitank
