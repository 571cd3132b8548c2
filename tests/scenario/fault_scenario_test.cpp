// Injected faults from a scenario's `faults:` list (docs/scenarios.md#faults): read and checked
// through the one schema (Fault::Visit / Validate) with the key's path in the message, wired
// into the plant's fault stage by the runner, and logged (fault_<i> columns, the supervisor's
// state, failed drives and bridged readings). Cases nobody plans for: a joint out of range, a
// fault after the end, overlapping windows, NaN on every channel.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

Scenario Load(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  return LoadScenarioString("name: faulty\nduration: 1.0\n" + yaml, "faulty.yaml", "", sets)
      .front();
}

std::string ErrorOf(const std::string& yaml) {
  try {
    RunScenario(Load(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

/// The CSV as columns by name.
struct Csv {
  std::vector<std::string> names;
  std::vector<std::vector<double>> rows;
  int Col(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return static_cast<int>(i);
    return -1;
  }
};

Csv ReadCsv(const std::string& path) {
  Csv csv;
  std::ifstream in(path);
  std::string line, cell;
  std::getline(in, line);
  for (std::stringstream ss(line); std::getline(ss, cell, ',');) csv.names.push_back(cell);
  while (std::getline(in, line)) {
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, cell, ',');)
      row.push_back(std::strtod(cell.c_str(), nullptr));
    csv.rows.push_back(row);
  }
  return csv;
}

RunResult RunWithLog(const Scenario& s, const std::string& folder) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_fault_scenario_test" / folder;
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  return RunScenario(s, opt);
}

const char* kMove =
    "trajectory: {start: 0.1, duration: 0.8, position: [0, 0.02, 0]}\n"
    "thresholds: {allow_unexecutable_motion: true}\n";

TEST(FaultScenario, ReadsEveryFieldThroughTheSchema) {
  const Scenario s = Load(
      "faults:\n"
      "  - {kind: lock, joint: 3, start: 0.5}\n"
      "  - {kind: nan, channel: tau, joint: 2, start: 0.2, duration: 0.05}\n"
      "  - {kind: dropout, channel: navigation, start: 0.3, duration: 0.5, flag: true}\n"
      "  - {kind: spikes, channel: wrench, component: 4, start: 0.1, magnitude: 5,"
      " probability: 0.2, seed: 7}\n");
  ASSERT_EQ(s.faults.size(), 4u);
  EXPECT_EQ(s.faults[0].kind, FaultKind::kLock);
  EXPECT_EQ(s.faults[0].joint, 3);
  EXPECT_FALSE(s.faults[0].duration.has_value());
  EXPECT_EQ(s.faults[1].channel, FaultChannel::kTau);
  ASSERT_TRUE(s.faults[1].duration.has_value());
  EXPECT_DOUBLE_EQ(*s.faults[1].duration, 0.05);
  EXPECT_TRUE(s.faults[2].flag);
  EXPECT_EQ(s.faults[3].component, 4);
  EXPECT_EQ(s.faults[3].seed, 7u);
  // The resolved scenario carries them (ScenarioToYaml -> load gives them back).
  const Scenario again = LoadScenarioString(ScenarioToYaml(s), "again.yaml", "", {}).front();
  ASSERT_EQ(again.faults.size(), 4u);
  EXPECT_EQ(again.faults[3].probability, 0.2);
  EXPECT_EQ(again.faults[2].channel, FaultChannel::kNavigation);
}

TEST(FaultScenario, BadFaultsAreConfigErrorsNamingTheKey) {
  EXPECT_NE(ErrorOf("faults: [{kind: lock, joint: 9, start: 0.1}]").find("faults[0].joint"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: lock, joint: -1, start: 0.1}]").find("faults[0].joint"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: limp, joint: 2, start: 1.5}]").find("faults[0].start"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: nan, channel: tau, joint: 1, start: 0.1, duration: 0}]")
                .find("faults[0].duration"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: delay, channel: theta, joint: 1, start: 0.1}]")
                .find("faults[0].delay_ticks"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: stuck, channel: navigation, joint: 1, start: 0.1}]")
                .find("faults[0].joint"),
            std::string::npos);
  EXPECT_NE(ErrorOf("faults: [{kind: bias, channel: tau, joint: 1, start: 0.1}]")
                .find("faults[0].magnitude"),
            std::string::npos);
  EXPECT_NE(ErrorOf("plant: {sensors: {wrist_ft: false}}\n"
                    "faults: [{kind: nan, channel: wrench, start: 0.1}]")
                .find("faults[0].channel"),
            std::string::npos);
  // Unknown kinds and keys are refused by the reader.
  EXPECT_THROW(Load("faults: [{kind: melt, joint: 1}]"), ConfigError);
  EXPECT_THROW(Load("faults: [{kind: lock, joint: 1, strat: 0.1}]"), ConfigError);
}

std::string LoadError(const std::string& yaml) {
  try {
    Load(yaml);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

// Every key the schema accepts does something: a key that does not apply to the fault's kind
// (or channel) is refused with its path and line, not silently ignored - whatever its value,
// the default included (channel: tau is the default channel).
TEST(FaultScenario, KeysThatDoNotApplyToTheKindAreRefused) {
  struct Case {
    const char* fault;
    const char* key;
  };
  const Case cases[] = {
      {"{kind: lock, joint: 3, channel: tau, start: 0.5}", "channel"},
      {"{kind: limp, joint: 5, channel: theta, start: 0.5}", "channel"},
      {"{kind: torque_limit, joint: 2, magnitude: 5, channel: dtau, start: 0.5}", "channel"},
      {"{kind: lock, joint: 3, magnitude: 2, start: 0.5}", "magnitude"},
      {"{kind: limp, joint: 3, component: 1, start: 0.5}", "component"},
      {"{kind: lock, joint: 3, seed: 4, start: 0.5}", "seed"},
      {"{kind: torque_scale, joint: 1, magnitude: 0.5, probability: 0.5, start: 0.5}",
       "probability"},
      {"{kind: nan, channel: tau, joint: 2, magnitude: 3, start: 0.5}", "magnitude"},
      {"{kind: nan, channel: tau, joint: 2, component: 0, start: 0.5}", "component"},
      {"{kind: bias, channel: theta, joint: 1, magnitude: 0.1, probability: 0.3, start: 0.5}",
       "probability"},
      {"{kind: bias, channel: theta, joint: 1, magnitude: 0.1, seed: 3, start: 0.5}", "seed"},
      {"{kind: stuck, channel: dtheta, joint: 1, delay_ticks: 3, start: 0.5}", "delay_ticks"},
      {"{kind: delay, channel: dtheta, joint: 1, delay_ticks: 3, flag: false, start: 0.5}",
       "flag"},
      {"{kind: spikes, channel: tau, joint: 1, magnitude: 1, flag: true, start: 0.5}", "flag"},
      {"{kind: dropout, channel: navigation, joint: 0, start: 0.5}", "joint"},
      {"{kind: dropout, channel: navigation, component: 2, start: 0.5}", "component"},
      {"{kind: nan, channel: navigation, component: 1, start: 0.5}", "component"},
      {"{kind: saturation, channel: wrench, joint: 1, magnitude: 3, start: 0.5}", "joint"},
  };
  for (const Case& c : cases) {
    const std::string error = LoadError(std::string("faults:\n  - ") + c.fault + "\n");
    EXPECT_NE(error.find(std::string("faults[0].") + c.key), std::string::npos)
        << c.fault << ": " << error;
    EXPECT_NE(error.find("faulty.yaml:4:"), std::string::npos) << error;  // the line of the key
    EXPECT_TRUE(error.find("does not apply") != std::string::npos ||
                error.find("applies to") != std::string::npos)
        << error;
  }
  // Where they apply, the same keys are read.
  const Scenario s = Load(
      "faults:\n"
      "  - {kind: noise, channel: navigation, component: 2, magnitude: 0.001, seed: 9, "
      "start: 0.5}\n"
      "  - {kind: nan, channel: wrench, component: 3, start: 0.5}\n"
      "  - {kind: intermittent, channel: tau, joint: 4, probability: 0.3, flag: true, seed: 2, "
      "start: 0.5}\n"
      "  - {kind: torque_scale, joint: 6, magnitude: 0.4, start: 0.5}\n");
  EXPECT_EQ(s.faults[0].component, 2);
  EXPECT_EQ(s.faults[0].seed, 9u);
  EXPECT_EQ(s.faults[1].component, 3);
  EXPECT_TRUE(s.faults[2].flag);
  EXPECT_DOUBLE_EQ(s.faults[3].magnitude, 0.4);
  // The writer leaves the keys out that do not apply, so a resolved scenario reads back.
  const std::string yaml = ScenarioToYaml(Load("faults: [{kind: lock, joint: 3, start: 0.5}]"));
  EXPECT_EQ(yaml.find("channel"), std::string::npos) << yaml;
  EXPECT_EQ(LoadScenarioString(yaml, "again.yaml", "", {}).front().faults.at(0).joint, 3);
  // A fault built in code with such a key away from its default is refused by Validate (run).
  Scenario code = Load(kMove);
  Fault lock;
  lock.kind = FaultKind::kLock;
  lock.joint = 3;
  lock.start = 0.5;
  lock.channel = FaultChannel::kTheta;
  code.faults = {lock};
  try {
    RunScenario(code);
    ADD_FAILURE() << "a lock with a channel ran";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("faults[0].channel"), std::string::npos) << e.what();
  }
}

bool AllFinite(const Csv& csv) {
  for (const auto& row : csv.rows)
    for (double v : row)
      if (!std::isfinite(v)) return false;
  return true;
}

TEST(FaultScenario, TheLogShowsTheFaultTimeline) {
  // 8 cm in 1.5 s: the locked joint 3 carries enough of the task to be detected (~0.45 s after
  // the lock; with 2 cm in 0.8 s the other joints take its share and it is not, within 1 s).
  const Scenario s = Load(
      "trajectory: {start: 0.1, duration: 1.5, position: [0, 0.08, 0]}\n"
      "thresholds: {allow_unexecutable_motion: true}\n"
      "faults:\n"
      "  - {kind: nan, channel: tau, joint: 2, start: 0.3, duration: 0.05}\n"
      "  - {kind: lock, joint: 3, start: 0.5}\n",
      {"duration=2.0"});
  const RunResult r = RunWithLog(s, "timeline");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const Csv csv = ReadCsv(r.csv_path);
  const int t = csv.Col("t"), f0 = csv.Col("fault_0"), f1 = csv.Col("fault_1");
  const int state = csv.Col("supervisor_state"), failed = csv.Col("failed_drives");
  const int bridged = csv.Col("bridged_readings");
  ASSERT_GE(f0, 0);
  ASSERT_GE(f1, 0);
  ASSERT_GE(state, 0);
  ASSERT_GE(failed, 0);
  ASSERT_GE(bridged, 0);
  EXPECT_EQ(csv.Col("fault_2"), -1);
  bool nan_bridged = false, lock_found = false;
  double t_detected = -1.0;
  for (const auto& row : csv.rows) {
    const double ti = row[static_cast<std::size_t>(t)];
    const auto at = [&](int c) { return row[static_cast<std::size_t>(c)]; };
    // The flags are 1 exactly in their windows (log rows between control ticks: 1e-9 slack).
    if (ti < 0.3 - 1e-9 || ti > 0.35 + 1e-9) {
      EXPECT_EQ(at(f0), 0.0) << ti;
    }
    if (ti > 0.3 + 1e-9 && ti < 0.35 - 1e-9) {
      EXPECT_EQ(at(f0), 1.0) << ti;
    }
    if (ti < 0.5 - 1e-9) {
      EXPECT_EQ(at(f1), 0.0) << ti;
    }
    if (ti > 0.5 + 1e-3) {
      EXPECT_EQ(at(f1), 1.0) << ti;  // actuator flags: from the last step
    }
    if (at(f0) == 1.0 && at(bridged) >= 1.0 && at(state) == 1.0) nan_bridged = true;
    if (at(failed) == 4.0 && !lock_found) {  // bit 2: joint 3
      lock_found = true;
      t_detected = ti;
    }
    if (ti < 0.5 - 1e-9) {
      EXPECT_EQ(at(failed), 0.0) << ti;
    }
    if (ti < 0.3 - 1e-9) {
      EXPECT_EQ(at(state), 0.0) << ti;
    }
  }
  EXPECT_TRUE(nan_bridged) << "the NaN torque reading was not bridged in degraded state";
  EXPECT_TRUE(lock_found) << "the locked joint 3 was not reported as failed";
  EXPECT_LT(t_detected, 1.5) << "detection time of the lock at 0.5 s";
  EXPECT_TRUE(AllFinite(csv));
}

TEST(FaultScenario, NaNOnEveryChannelEndsInAFiniteSafeHold) {
  const Scenario s = Load(std::string(kMove) +
                          "faults:\n"
                          "  - {kind: nan, channel: theta, start: 0.3}\n"
                          "  - {kind: nan, channel: dtheta, start: 0.3}\n"
                          "  - {kind: nan, channel: tau, start: 0.3}\n"
                          "  - {kind: nan, channel: dtau, start: 0.3}\n"
                          "  - {kind: nan, channel: navigation, start: 0.3}\n"
                          "  - {kind: nan, channel: wrench, start: 0.3}\n");
  const RunResult r = RunWithLog(s, "all_nan");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_TRUE(std::isfinite(r.metrics.max_motor_torque));
  const Csv csv = ReadCsv(r.csv_path);
  EXPECT_TRUE(AllFinite(csv));
  const int state = csv.Col("supervisor_state");
  ASSERT_GE(state, 0);
  EXPECT_EQ(csv.rows.back()[static_cast<std::size_t>(state)], 2.0) << "no safe hold";
}

TEST(FaultScenario, OverlappingWindowsApplyInListOrder) {
  // A bias on top of a NaN stays NaN (bridged); two locks of the same joint are one lock; a
  // torque limit inside a limp window changes nothing. The run stays finite and complete.
  const Scenario s = Load(std::string(kMove) +
                          "faults:\n"
                          "  - {kind: nan, channel: tau, joint: 4, start: 0.2, duration: 0.04}\n"
                          "  - {kind: bias, channel: tau, joint: 4, start: 0.21, duration: 0.04,"
                          " magnitude: 1}\n"
                          "  - {kind: lock, joint: 6, start: 0.4}\n"
                          "  - {kind: lock, joint: 6, start: 0.45, duration: 0.1}\n"
                          "  - {kind: limp, joint: 5, start: 0.6}\n"
                          "  - {kind: torque_limit, joint: 5, start: 0.65, magnitude: 1}\n");
  const RunResult r = RunWithLog(s, "overlap");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const Csv csv = ReadCsv(r.csv_path);
  EXPECT_TRUE(AllFinite(csv));
  ASSERT_GE(csv.Col("fault_5"), 0);
}

TEST(FaultScenario, ASafeHoldAtTheStartKeepsTheTankInTheBooks) {
  // A NaN reading from t = 0: nothing to bridge from, so the cascade holds until the reading is
  // good and activates then. The tank holds T(0) = 2 J throughout; its energy must be in the
  // books from t = 0 (before: the hold reported T = 0 J, and the true-energy book saw 2 J appear
  // at the activation: margin -2 J, min T 0, a false FAIL).
  const Scenario s =
      Load(std::string(kMove) + "faults: [{kind: nan, joint: 0, start: 0.0, duration: 0.05}]\n");
  const RunResult r = RunWithLog(s, "nan_at_start");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_NEAR(r.metrics.min_tank_energy, 2.0, 0.01);
  EXPECT_GE(r.passivity.true_energy, -0.005);
  EXPECT_GE(r.metrics.passivity_margin, -0.005);
  const Csv csv = ReadCsv(r.csv_path);
  const int t = csv.Col("t"), T = csv.Col("tank_T"), state = csv.Col("control_status");
  ASSERT_GE(T, 0);
  ASSERT_GE(state, 0);
  bool held = false;
  for (const auto& row : csv.rows) {
    if (row[static_cast<std::size_t>(t)] > 0.04) break;
    EXPECT_NEAR(row[static_cast<std::size_t>(T)], 2.0, 1e-9) << row[static_cast<std::size_t>(t)];
    held = held || (static_cast<unsigned>(row[static_cast<std::size_t>(state)]) & 4u) != 0u;
  }
  EXPECT_TRUE(held) << "the run did not start in the safe hold (kControlBadInput)";
  EXPECT_TRUE(r.passed()) << r.message;
}

TEST(FaultScenario, ARecoveryFromAHoldDoesNotRefillTheTank) {
  // Without the supervisor a NaN reading holds the cascade and a good one re-activates it; the
  // re-activation used to reset T to T(0): energy from nowhere. tank_depletion drains the 0.3 J
  // tank to about 0.13 J before the fault at 2.0 s; after the recovery T stays there.
  const Scenario s =
      LoadScenarioString(
          "name: drained\nduration: 2.5\ntrajectory: {kind: step, start: 0.3, position: [0, 0.08, "
          "0]}\n"
          "controller: {observer_kind: p, k_const_scale: 0.5, supervisor: {enabled: false},\n"
          "  tank: {initial_energy: 0.3, epsilon: 0.1, band: 0.1, delta: 0.1}}\n"
          "faults: [{kind: nan, joint: 0, start: 2.0, duration: 0.05}]\n",
          "drained.yaml", "", {})
          .front();
  const RunResult r = RunWithLog(s, "recovery");
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_LT(r.metrics.final_tank_energy, 0.2) << "the recovery refilled the tank";
  EXPECT_GE(r.passivity.true_energy, -0.005);
}

}  // namespace
}  // namespace orbitank
