// Issue 10's honest verdicts: worst-interval passivity margins, status counts, the checks that
// fail a run with a tank deficit / T < epsilon / a passed joint limit / a NaN, and the rejection
// of motions that cannot be executed. Each case passed silently before.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"
#include "orbitank/scenario/motion_check.hpp"
#include "orbitank/scenario/passivity_margin.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "orbitank/scenario/verdict.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

const Check* Find(const std::vector<Check>& checks, const std::string& name) {
  for (const auto& c : checks)
    if (c.metric == name) return &c;
  return nullptr;
}

Scenario Builtin(const std::string& name, const std::string& variant,
                 const std::vector<std::string>& sets = {}) {
  for (const Scenario& s : LoadScenario(name, sets))
    if (s.variant == variant) return s;
  ADD_FAILURE() << name << "/" << variant << " not found";
  return Scenario();
}

TEST(WorstInterval, FindsGenerationAfterEarlyDissipation) {
  // m(t) rises by 0.3 J (dissipation) and then falls by 0.2 J (generation): the margin from
  // t = 0 never goes below 0, the worst interval [1, 3] has -0.2 J.
  WorstInterval w;
  const double m[] = {0.0, 0.3, 0.25, 0.1, 0.2};
  for (int k = 0; k < 5; ++k) w.Add(k, m[k]);
  EXPECT_NEAR(w.worst(), -0.2, 1e-15);
  EXPECT_EQ(w.t_start(), 1.0);
  EXPECT_EQ(w.t_end(), 3.0);
}

TEST(WorstInterval, PassiveSignalHasZeroMargin) {
  WorstInterval w;
  for (int k = 0; k < 10; ++k) w.Add(k, 0.1 * k);
  EXPECT_EQ(w.worst(), 0.0);
}

TEST(PassivityBook, StorageJumpOfAReferenceStepIsNotGeneration) {
  PassivityBook b;
  PassivitySample s;
  s.ctrl_storage = 0.0;
  b.Add(s);
  s.t = 1.0;
  s.ctrl_storage = 0.5;  // x_d stepped: V1 jumps by 0.5 J through the reference
  s.reference_jump = true;
  b.Add(s);
  s.t = 2.0;
  s.ctrl_storage = 0.6;  // then 0.1 J appear without port work: generation
  s.reference_jump = false;
  b.Add(s);
  EXPECT_NEAR(b.Result().ctrl_interval, -0.1, 1e-12);
}

// The tank-worth scenario: K_c(q) under a 25 N load, two cycles. The old margin (from t = 0)
// read -0.035 J for the no-tank run; the energy it generated over the worst interval is ~0.22 J.
TEST(TankWorth, WithoutTankTheWorstIntervalShowsTheGeneratedEnergy) {
  const RunResult r = RunScenario(Builtin("tank_worth", "no_tank"));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT(r.passivity.ctrl_interval, -0.1);
  EXPECT_LT(r.passivity.ctrl_interval, r.metrics.passivity_margin - 0.1)
      << "the worst interval must see what the margin from t = 0 hides";
  EXPECT_EQ(r.status_counts.singular, 0) << "the path must stay clear of the singular region";
  // The same run with a passivity requirement fails, with the reason named.
  Scenario s = Builtin("tank_worth", "no_tank");
  s.thresholds.min_interval_margin = -0.05;
  std::vector<Check> checks;
  AppendVerdictChecks(s, r.passivity, r.status_counts, r.metrics, &checks);
  const Check* c = Find(checks, "interval_passivity_margin");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->pass);
}

TEST(Verdict, DeficitJointLimitAndNaNFailUnlessAllowed) {
  Scenario s = Builtin("step_response", "multi_rate");
  Metrics m;
  m.min_tank_energy = 1.0;
  StatusCounts c;
  c.tank_deficit = 3;
  c.joint_limit = 7;
  c.non_finite = 1;
  std::vector<Check> checks;
  AppendVerdictChecks(s, PassivityMargins(), c, m, &checks);
  for (const char* name : {"tank_deficit_ticks", "joint_limit_ticks", "non_finite_ticks"}) {
    const Check* k = Find(checks, name);
    ASSERT_NE(k, nullptr) << name;
    EXPECT_FALSE(k->pass) << name;
  }
  ASSERT_NE(Find(checks, "tank_above_epsilon"), nullptr);
  EXPECT_TRUE(Find(checks, "tank_above_epsilon")->pass);
  m.min_tank_energy = ActiveTank(s)->epsilon - 2e-3;  // below epsilon beyond the tolerance
  checks.clear();
  AppendVerdictChecks(s, PassivityMargins(), c, m, &checks);
  EXPECT_FALSE(Find(checks, "tank_above_epsilon")->pass);
  // Explicitly allowed: no check (a NaN is never allowed).
  s.thresholds.allow_tank_deficit = s.thresholds.allow_joint_limit = true;
  s.thresholds.allow_tank_below_epsilon = true;
  checks.clear();
  AppendVerdictChecks(s, PassivityMargins(), c, m, &checks);
  EXPECT_EQ(Find(checks, "tank_deficit_ticks"), nullptr);
  EXPECT_EQ(Find(checks, "joint_limit_ticks"), nullptr);
  EXPECT_EQ(Find(checks, "tank_above_epsilon"), nullptr);
  ASSERT_NE(Find(checks, "non_finite_ticks"), nullptr);
}

// Issue 10, item 4: a 2-tick delay (before the torque-loop defaults were retuned; 8 ticks now)
// drove the tank to 0 with a deficit while the status said "completed". With the position
// thresholds off (as a user exploring delays would), the run passed; now it fails for the deficit,
// T < epsilon and the joint limit, and the counts say why.
TEST(Verdict, DelayedRunWithADeficitFailsWithTheReason) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_verdict_test" / "delay";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  // The unprotected law beyond its delay margin (the fault supervisor would hold the arm).
  const Scenario s = Builtin("point_to_point", "impedance",
                             {"plant.sensors.delay_ticks=8", "controller.supervisor.enabled=false",
                              "thresholds.max_position_error=~", "thresholds.min_tank_energy=~",
                              "thresholds.min_passivity_margin=~"});
  const RunResult r = RunScenario(s, opt);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.status_counts.tank_deficit, 0);
  EXPECT_GT(r.status_counts.saturated, 0);
  EXPECT_GT(r.status_counts.joint_limit, 0);
  EXPECT_FALSE(r.passed());
  for (const char* name : {"tank_deficit_ticks", "tank_above_epsilon", "joint_limit_ticks"}) {
    const Check* k = Find(r.checks, name);
    ASSERT_NE(k, nullptr) << name;
    EXPECT_FALSE(k->pass) << name;
  }
  std::ifstream js(r.summary_path);
  std::stringstream ss;
  ss << js.rdbuf();
  EXPECT_NE(ss.str().find("\"status_counts\": {\"ticks\": 28001, \"saturated\": "),
            std::string::npos);
  EXPECT_NE(ss.str().find("\"true_energy_margin\": "), std::string::npos);
  EXPECT_NE(ss.str().find("\"passed\": false"), std::string::npos);
}

// A run that is meant to show an instability (delay_sweep beyond the margin) must not read
// PASS, and its claim must be able to fail: evidence is required, and a stable run fails.
TEST(Verdict, ExpectedInstabilityNeedsEvidence) {
  Scenario s = Builtin("point_to_point", "impedance");
  s.thresholds = ThresholdConfig();
  s.thresholds.expect_unstable = true;
  s.thresholds.max_position_error = 0.002;  // an upper bound: a stable run meets it
  try {
    ValidateScenario(s);
    FAIL() << "expect_unstable without evidence accepted";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("thresholds.expect_unstable"), std::string::npos)
        << e.what();
  }
  s.thresholds.min_position_error = 0.01;
  EXPECT_NO_THROW(ValidateScenario(s));
}

TEST(Verdict, ExpectedInstabilityIsShownOrTheRunFails) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_verdict_test" / "unstable";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  const std::vector<std::string> claim = {
      "thresholds.max_position_error=~",   "thresholds.min_tank_energy=~",
      "thresholds.min_passivity_margin=~", "thresholds.min_true_energy_margin=~",
      "thresholds.expect_unstable=true",   "thresholds.min_position_error=0.01"};
  std::vector<std::string> delayed = claim;
  delayed.push_back("plant.sensors.delay_ticks=8");
  const RunResult bad = RunScenario(Builtin("point_to_point", "impedance", delayed), opt);
  ASSERT_EQ(bad.status, RunStatus::kCompleted) << bad.message;
  EXPECT_GT(bad.metrics.max_position_error, 0.01);
  EXPECT_TRUE(bad.passed());
  EXPECT_EQ(Verdict(bad), "UNSTABLE (expected)");
  EXPECT_EQ(VerdictTally({bad}), "1 runs, 0 passed, 1 unstable as expected, 0 failed");
  std::ifstream js(bad.summary_path);
  std::stringstream ss;
  ss << js.rdbuf();
  EXPECT_NE(ss.str().find("\"verdict\": \"UNSTABLE (expected)\""), std::string::npos);

  // The same claim on the undelayed, stable loop is false: FAIL, not PASS.
  const RunResult good = RunScenario(Builtin("point_to_point", "impedance", claim), opt);
  ASSERT_EQ(good.status, RunStatus::kCompleted) << good.message;
  EXPECT_LT(good.metrics.max_position_error, 0.01);
  EXPECT_FALSE(good.passed());
  EXPECT_EQ(Verdict(good), "FAIL");

  // A divergence is proof of the instability; without the claim it fails.
  RunResult diverged = good;
  diverged.status = RunStatus::kDiverged;
  EXPECT_TRUE(diverged.passed());
  diverged.scenario.thresholds.expect_unstable = false;
  EXPECT_FALSE(diverged.passed());
}

TEST(MotionCheck, MotionThatEndsAfterTheRunIsRejected) {
  // Issue 10, item 7: a target beyond reach was stretched x100+ and the run passed.
  const Scenario s = Builtin("point_to_point", "impedance", {"trajectory.position=[0, 0, 0.9]"});
  try {
    RunScenario(s);
    ADD_FAILURE() << "not rejected";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("cannot be executed within the run"), std::string::npos)
        << e.what();
  }
  // Allowed explicitly: it runs, and the summary says why it could not do the motion.
  const Scenario a = Builtin("point_to_point", "impedance",
                             {"trajectory.position=[0, 0, 0.9]",
                              "thresholds.allow_unexecutable_motion=true", "duration=0.2"});
  const RunResult r = RunScenario(a);
  EXPECT_NE(r.motion_problem.find("after duration"), std::string::npos) << r.motion_problem;
  EXPECT_NE(SummaryJson(r).find("\"motion_problem\": \"the motion ends at"), std::string::npos);
}

TEST(MotionCheck, TargetOutsideTheWorkspaceIsRejectedEvenWithTimeToSpare) {
  const Scenario s =
      Builtin("point_to_point", "impedance", {"trajectory.position=[0, 0, 2.5]", "duration=9000"});
  const Robot robot = BuildRobot(s);
  const std::string why = MotionProblem(s, robot, PlanTrajectory(s, robot));
  EXPECT_NE(why.find("outside the reachable workspace"), std::string::npos) << why;
  // Every built-in motion is executable.
  for (const auto& name : BuiltinScenarioNames())
    for (const Scenario& b : LoadBuiltinScenario(name)) {
      const Robot rb = BuildRobot(b);
      EXPECT_EQ(MotionProblem(b, rb, PlanTrajectory(b, rb)), "") << b.full_name();
    }
}

// The true-energy book (docs/interpretation.md, "True energy book"): the plant's physical energy
// plus the controller's own storages. Before, the book missed two storages of the controller -
// the gravity compensation's potential and the torque loop's shaping of the motor inertia - and
// read -0.17 J (fixed base, constant stiffness, no tank) and -0.28 J (5 cm step in orbit) for
// loops that the controller's book V1 found passive (-0.0001 J, -0.021 J).
TEST(TrueEnergyBook, ControllerStoragesBalanceThePlantsEnergy) {
  // The arm is lifted by 0.3 J through the gravity compensation and the motors spin up by
  // 0.2 J that the torque loop supplies: no generation. Then 0.05 J appear from nowhere.
  PassivityBook b;
  PassivitySample s;
  s.impedance = true;
  b.Add(s);
  s.t = 1.0;
  s.plant_energy = 0.5;
  s.gravity_storage = -0.3;
  s.torque_loop_storage = -0.2;
  b.Add(s);
  EXPECT_NEAR(b.Result().true_energy, 0.0, 1e-12);
  s.t = 2.0;
  s.plant_energy = 0.55;
  b.Add(s);
  EXPECT_NEAR(b.Result().true_energy, -0.05, 1e-12);
}

// Constant K and D, no tank: the loop cannot generate energy. The gravity compensation of the
// fixed base lifts the arm in the null space after the step (+0.18 J of gravity potential).
TEST(TrueEnergyBook, FixedBaseConstantStiffnessStepIsPassive) {
  const RunResult r = RunScenario(Builtin("step_response", "multi_rate",
                                          {"model.base=fixed", "controller.stiffness_mode=constant",
                                           "controller.tank.enabled=false", "duration=2.5"}));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.passivity.ctrl_interval, -0.005);
  EXPECT_GT(r.passivity.true_energy, -0.005);  // was -0.173 J
}

// In orbit (no gravity) the torque loop's B - B_theta is the storage that was missing: the true
// book now agrees with the controller's V1 to a few mJ.
TEST(TrueEnergyBook, OrbitStepAgreesWithTheControllersBook) {
  const RunResult r = RunScenario(Builtin("step_response", "multi_rate", {"duration=2.5"}));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.passivity.true_energy, -0.03);  // was -0.28 J
  EXPECT_NEAR(r.passivity.true_energy, r.passivity.ctrl_interval, 0.01);
}

// The tank's credit against physics: a loop whose damping dissipates 0.01 J per second, and a
// tank that books it once (honest) or twice (energy that never left the plant). The verdict of a
// tank run (no limit of its own: issue 10's -0.005 J) must fail the second.
double TrueMarginWithRefill(double refill_factor) {
  PassivityBook b;
  PassivitySample s;
  s.impedance = true;
  s.tank_energy = 2.0;
  s.plant_energy = 1.0;
  for (int k = 0; k <= 100; ++k) {
    s.t = 0.01 * k;
    s.plant_energy = 1.0 - 0.01 * s.t;                 // dissipated by the damping
    s.tank_energy = 2.0 + refill_factor * 0.01 * s.t;  // booked into the tank
    b.Add(s);
  }
  const PassivityMargins r = b.Result();
  EXPECT_DOUBLE_EQ(r.true_energy_explained, r.true_energy);  // no named port works here
  return r.true_energy;
}

TEST(Verdict, ATankCreditedWithEnergyThePlantDidNotDissipateFails) {
  const Scenario s = Builtin("tank_depletion", "small_tank");
  ASSERT_FALSE(s.thresholds.min_true_energy_margin.has_value());  // the default limit applies
  for (const double factor : {1.0, 2.0}) {
    PassivityMargins p;
    p.true_energy = p.true_energy_explained = TrueMarginWithRefill(factor);
    p.ctrl_interval = 0.0;
    std::vector<Check> checks;
    AppendVerdictChecks(s, p, StatusCounts(), Metrics(), &checks);
    const Check* c = Find(checks, "true_energy_with_ports");
    ASSERT_NE(c, nullptr);
    EXPECT_DOUBLE_EQ(c->limit, kTrueEnergyMarginTarget);
    if (factor == 1.0) {
      EXPECT_NEAR(p.true_energy, 0.0, 1e-12);
      EXPECT_TRUE(c->pass);
    } else {
      EXPECT_NEAR(p.true_energy, -0.01, 1e-12);  // the doubled credit
      EXPECT_FALSE(c->pass) << "a tank that books twice the dissipation must fail";
    }
  }
}

// A run meant to show a violation (tank_worth/no_tank) passes only if it shows it.
TEST(Verdict, ACounterexampleMustShowItsViolation) {
  const Scenario s = Builtin("tank_worth", "no_tank");
  ASSERT_TRUE(s.thresholds.max_true_energy_margin.has_value());
  for (const double margin : {-0.18, -0.004}) {
    PassivityMargins p;
    p.true_energy = p.true_energy_explained = margin;
    std::vector<Check> checks;
    AppendVerdictChecks(s, p, StatusCounts(), Metrics(), &checks);
    const Check* c = Find(checks, "true_energy_violation");
    ASSERT_NE(c, nullptr);
    EXPECT_EQ(c->pass, margin < -0.1) << margin;
    EXPECT_EQ(Find(checks, "true_energy_with_ports"), nullptr);  // no tank: no default limit
  }
}

// The law's torque does its work on the motors; booked at the link rate, the tank was credited
// with the work the law does on the joint springs while they wind up: -0.066 J of the true book
// in the 8 cm step with 55 Nm joint torques (docs/interpretation.md#tank-port-rate).
TEST(TrueEnergyBook, TankDepletionStepStaysPassiveAgainstTheTrueEnergy) {
  const RunResult r = RunScenario(Builtin("tank_depletion", "small_tank", {"duration=2.0"}));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GE(r.passivity.true_energy, kTrueEnergyMarginTarget);  // was -0.066 J
  EXPECT_GT(r.metrics.min_tank_energy, 0.099);                  // the tank still pays
}

// The named ports: a loop whose only generation is the base reaction (or the null-space torque,
// or the torque loop) reads negative in the true book and passive with the ports; each port's
// work over the worst interval is reported. Generation beyond the ports still shows.
TEST(TrueEnergyBook, NamedPortsExplainTheirOwnGenerationAndNothingElse) {
  for (int port = 0; port < 3; ++port) {
    for (const double extra : {0.0, 0.01}) {  // extra: generation that no port explains [W]
      PassivityBook b;
      for (int k = 0; k <= 100; ++k) {
        PassivitySample s;
        s.t = 0.01 * k;
        // 0.1 W generated over 1 s (after 0.5 s of nothing): the plant's energy grows.
        const double p = s.t > 0.5 ? 0.1 : 0.0;
        s.plant_energy = 1.0 + 0.1 * std::max(0.0, s.t - 0.5) + extra * s.t;
        (port == 0   ? s.base_reaction_power
         : port == 1 ? s.nullspace_power
                     : s.torque_loop_power) = p;
        b.Add(s);
      }
      const PassivityMargins r = b.Result();
      EXPECT_NEAR(r.true_energy, -0.05 - extra, 2e-3) << port;
      EXPECT_NEAR(r.true_energy_explained, -extra, 1e-3) << port << " " << extra;
      const double in_interval[3] = {r.explained_base, r.explained_nullspace, r.explained_loop};
      if (extra > 0.0) {
        EXPECT_NEAR(in_interval[port], 0.05, 2e-3) << port;
      }
      const Scenario sc = Builtin("tank_depletion", "small_tank");
      std::vector<Check> checks;
      AppendVerdictChecks(sc, r, StatusCounts(), Metrics(), &checks);
      const Check* c = Find(checks, "true_energy_with_ports");
      ASSERT_NE(c, nullptr);
      EXPECT_EQ(c->pass, extra == 0.0) << port << " " << extra;
    }
  }
}

// Found from outside: the wall at 8000 N/m instead of 3000 pushed the bus harder, and the per-run
// limit on the true margin (-0.33 J) failed a run whose extra "generation" is law (36)'s base
// reaction (true -0.40 J). Judged with the named ports, the run is judged on what no port explains.
TEST(Verdict, AStifferWallIsJudgedWithTheBaseReactionAsAPort) {
  const RunResult r = RunScenario(
      Builtin("interaction", "wall_tank",
              {"plant.walls=[{anchor: frame_start, point: [0, 0, -0.03], normal: [0, 0, 1], "
               "stiffness: 8000, damping: 30, friction: 0.1}]"}));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT(r.passivity.true_energy, -0.35);  // the base reaction is in the true book
  EXPECT_GT(r.passivity.base_reaction_work, 0.35);
  EXPECT_GT(r.passivity.true_energy_explained, -0.013);
  const Check* c = Find(r.checks, "true_energy_with_ports");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->pass) << c->value;
  EXPECT_TRUE(r.passed());
}

}  // namespace
}  // namespace orbitank

namespace orbitank {
namespace {

// A synthetic run whose only generation is one named port's: `watts` for 1 s after 0.5 s of
// nothing, the plant's energy growing by the same amount.
PassivityMargins OnePortGenerating(int port, double watts) {
  PassivityBook b;
  for (int k = 0; k <= 150; ++k) {
    PassivitySample s;
    s.t = 0.01 * k;
    const double p = s.t > 0.5 ? watts : 0.0;
    s.plant_energy = 1.0 + watts * std::max(0.0, s.t - 0.5);
    (port == 0 ? s.torque_loop_power : port == 1 ? s.base_reaction_power : s.nullspace_power) = p;
    b.Add(s);
  }
  return b.Result();
}

// Found defect: the ports' sum absorbed any generation, so the torque loop of a limp joint
// supplying 9.2 J turned a true margin of -7.22 J into -0.006 J. A port beyond its budget
// explains nothing: the run fails by the port's name, judged on the true book alone.
TEST(Verdict, APortBeyondItsBudgetFailsByName) {
  const Scenario sc = Builtin("tank_depletion", "small_tank");
  for (int port = 0; port < 3; ++port) {
    const NamedPortBudget& budget = kNamedPortBudgets[port];
    for (const double factor : {0.5, 20.0}) {       // half the budget, 20 x the budget
      const double watts = factor * budget.budget;  // over 1 s: the generation [J]
      const PassivityMargins r = OnePortGenerating(port, watts);
      EXPECT_NEAR(r.*budget.generation, watts, 0.01 * watts) << budget.check;
      EXPECT_LT(r.true_energy, -0.4 * watts) << budget.check;  // the true book sees it all
      // The sum explains it all (but the trapezoid's half tick at the power's step: 0.5 %).
      EXPECT_GT(r.true_energy_explained, -0.006 * watts) << budget.check;
      std::vector<Check> checks;
      AppendVerdictChecks(sc, r, StatusCounts(), Metrics(), &checks);
      const Check* sum = Find(checks, "true_energy_with_ports");
      ASSERT_NE(sum, nullptr);
      const bool within = factor < 1.0;
      EXPECT_EQ(sum->pass, within) << budget.check << " " << sum->value;
      EXPECT_DOUBLE_EQ(JudgedTrueEnergyMargin(r), within ? r.true_energy_explained : r.true_energy);
      const Check* named = Find(checks, budget.check);
      if (within) {
        EXPECT_EQ(named, nullptr) << budget.check;
      } else {
        ASSERT_NE(named, nullptr) << budget.check;  // the reason names the port
        EXPECT_FALSE(named->pass);
        EXPECT_DOUBLE_EQ(named->limit, budget.budget);
      }
      for (const NamedPortBudget& other : kNamedPortBudgets) {
        if (&other != &budget) {
          EXPECT_EQ(Find(checks, other.check), nullptr) << other.check;
        }
      }
    }
  }
}

// A port beyond its budget whose energy the plant dissipated elsewhere (tank_depletion's 8 cm
// step: torque loop 0.055 J, null space 0.068 J, true book -0.0001 J) needs no explaining: the
// true book alone passes, and so does the run.
TEST(Verdict, APortBeyondItsBudgetIsNotNeededWhenTheTrueBookPasses) {
  const Scenario sc = Builtin("tank_depletion", "small_tank");
  PassivityMargins r = OnePortGenerating(0, 2.0);  // 2 J through the torque loop ...
  r.true_energy = -0.001;                          // ... that the plant dissipated
  std::vector<Check> checks;
  AppendVerdictChecks(sc, r, StatusCounts(), Metrics(), &checks);
  const Check* sum = Find(checks, "true_energy_with_ports");
  ASSERT_NE(sum, nullptr);
  EXPECT_TRUE(sum->pass);
  EXPECT_DOUBLE_EQ(sum->value, -0.001);
  EXPECT_EQ(Find(checks, "torque_loop_generation"), nullptr);
}

// The case itself: the limp joint 5 under the impedance reconfiguration, judged as an ordinary
// run (expect_unstable off): the torque-loop port generated joules, the run fails by its name.
TEST(Verdict, TheLimpJointRunFailsOnItsTorqueLoopPort) {
  const RunResult r = RunScenario(
      Builtin("faults", "limp5_impedance_reconfigure", {"thresholds.expect_unstable=false"}));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT(r.passivity.true_energy, -1.0);
  EXPECT_GT(r.passivity.generation_loop, 1.0);
  const Check* loop = Find(r.checks, "torque_loop_generation");
  ASSERT_NE(loop, nullptr);
  EXPECT_FALSE(loop->pass);
  const Check* sum = Find(r.checks, "true_energy_with_ports");
  ASSERT_NE(sum, nullptr);
  EXPECT_FALSE(sum->pass);
  EXPECT_DOUBLE_EQ(sum->value, r.passivity.true_energy);  // the ports' credit withdrawn
  EXPECT_FALSE(r.passed());
}

}  // namespace
}  // namespace orbitank
