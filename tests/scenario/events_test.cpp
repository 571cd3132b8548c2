// Timed events (docs/scenarios.md#events): the schema names the failing key (events[i].key),
// the run applies each event at its tick, logs it (the `event` column, summary.json) and
// measures it; a stiffness change under contact is paid by the tank and bumpless, a step of the
// stiffness is not and fails max_event_torque_jump.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

// Pressing a wall 1.5 cm deep (the interaction scenario's wall), held from t = 1.5 s.
const std::string kWall = R"(
name: wall_events
duration: 2.4
trajectory:
  kind: waypoints
  start: 0.3
  waypoints:
    - {position: [0.0, 0.0, -0.045], duration: 1.2, hold: 1.0}
controller: {observer_kind: p}
plant:
  base_attitude_control: {enabled: true, max_torque: 30.0}
  walls:
    - {anchor: frame_start, point: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0], stiffness: 3000,
       damping: 30}
)";

Scenario Load(const std::string& yaml) {
  const auto v = LoadScenarioString(yaml, "in.yaml", "");
  EXPECT_EQ(v.size(), 1u);
  return v.front();
}

std::string CheckError(const std::string& yaml) {
  try {
    CheckScenario(Load(yaml));
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

void ExpectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

const Check* FindCheck(const RunResult& r, const std::string& metric) {
  for (const Check& c : r.checks)
    if (c.metric == metric) return &c;
  return nullptr;
}

TEST(Events, SchemaErrorsNameTheEventAndKey) {
  const std::string base = "name: a\nduration: 2.0\ntrajectory: {kind: hold}\n";
  ExpectContains(CheckError(base + "events:\n  - {stiffness: [900, 900, 900, 300, 300, 300]}\n"),
                 "events[0].t: is required");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, mode: position}\n  - {t: 2.5, "
                                   "tank: off}\n"),
                 "events[1].t: 2.5 s is after the end of the run");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, stiffness: [900, 900]}\n"),
                 "events[0].stiffness: needs 6 values");
  ExpectContains(
      CheckError(base + "events:\n  - {t: 1.0, stiffness: [900, 900, 900, 0, 300, 300]}\n"),
      "events[0].stiffness: value 4 must be in (0, 1e+06], got 0");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0}\n"), "events[0]: changes nothing");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, mode: fast}\n"), "mode");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, ramp_time: 0, damping_ratio: [1, 1, 1, "
                                   "1, 1, 1]}\n"),
                 "events[0].ramp_time: must be in (0, 60] s");
  // ramp_time without a gain to ramp would be ignored: refused (a mode blends over
  // controller.mode_blend_time).
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, mode: position, ramp_time: 0.5}\n"),
                 "in.yaml:5:41: events[0].ramp_time: applies to stiffness, damping_ratio and "
                 "nullspace_* changes only");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, wrench: [1, 0, 0, 0, 0, 0], "
                                   "ramp_time: 0.5}\n"),
                 "events[0].ramp_time: applies to");
  // A goal: 3 finite values; its duration only with it; two goals on one tick clash.
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, goal: [0.1, 0.0]}\n"),
                 "events[0].goal: needs 3 values");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, mode: position, goal_duration: 2}\n"),
                 "events[0].goal_duration: applies to a goal change only");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, goal: [0, 0, 0.01], goal_duration: 0}\n"),
                 "events[0].goal_duration: must be in (0, 600] s");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, goal: [0, 0, 0.01]}\n"
                                   "  - {t: 1.0, goal: [0, 0.01, 0]}\n"),
                 "events[1].t: changes the goal 0 s after events[0]");
  // A goal the arm cannot reach in the run is refused like a waypoint.
  ExpectContains(
      CheckError(base + "events:\n  - {t: 1.0, goal: [0, 0, 0.05], goal_duration: 1.5}\n"),
      "the motion ends at t = ");
  ExpectContains(CheckError(base + "events:\n  - {t: -0.5, tank: off}\n"),
                 "events[0].t: must be finite and >= 0 s");
  // A NaN never reaches the controller: the reader refuses non-finite numbers.
  ExpectContains(CheckError(base + "events:\n  - {t: .nan, tank: off}\n"),
                 "events[0].t: expected a number, got '.nan'");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, nullspace_stiffness: .inf}\n"),
                 "events[0].nullspace_stiffness: expected a number, got '.inf'");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, nullspace_damping: -2}\n"),
                 "events[0].nullspace_damping: must be finite and >= 0");
  // Two changes of the same quantity on one tick (or within the first one's ramp) are refused.
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, stiffness: [9, 9, 9, 3, 3, 3]}\n"
                                   "  - {t: 1.0, damping_ratio: [1, 1, 1, 1, 1, 1]}\n"),
                 "events[1].t: changes the stiffness / damping 0 s after events[0]");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, mode: position}\n"
                                   "  - {t: 1.02, mode: impedance}\n"),
                 "events[1].t: changes the mode 0.02 s after events[0]");
  ExpectContains(CheckError(base + "events:\n  - {t: 1.0, tank: off}\n  - {t: 1.0, tank: on}\n"),
                 "events[1].t: changes the tank");
  // Different quantities on one tick are fine, in either order of the list.
  EXPECT_NO_THROW(CheckScenario(Load(base + "events:\n  - {t: 1.0, tank: off}\n"
                                            "  - {t: 1.0, stiffness: [900, 900, 900, 300, 300, "
                                            "300]}\n  - {t: 0.5, mode: position}\n")));
}

TEST(Events, StiffnessChangeUnderContactIsPaidByTheTankAndBumpless) {
  const std::string out =
      (fs::temp_directory_path() / ("orbitank_events_" + std::to_string(getpid()))).string();
  Scenario s = Load(kWall +
                    "events:\n  - {t: 1.8, stiffness: [1600, 1600, 1600, 400, 400, 400]}\n"
                    "thresholds: {max_event_torque_jump: 0.25}\n");
  Scenario unchanged = Load(kWall);
  RunOptions o;
  o.out_dir = out;
  const RunResult r = RunScenario(s, o);
  const RunResult r0 = RunScenario(unchanged);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 1u);
  const EventOutcome& e = r.events[0];
  EXPECT_TRUE(e.applied);
  EXPECT_NEAR(e.tick_time, 1.8, 1e-9);
  // Twice the stiffness presses harder: about twice the spring force beyond the wall's share.
  EXPECT_GT(r.metrics.max_contact_force, 1.4 * r0.metrics.max_contact_force);
  // The tank paid for it (energy out of the tank), no deficit, T stays above epsilon, and the
  // controller's passivity margin is the same as without the change.
  EXPECT_EQ(r.status_counts.tank_deficit, 0);
  EXPECT_GT(r.metrics.min_tank_energy, 0.1);
  EXPECT_LT(r.metrics.final_tank_energy, r0.metrics.final_tank_energy - 1e-3);
  EXPECT_GT(r.passivity.ctrl_interval, -0.01);
  // Bumpless: the per-tick torque change from the event on stays within the largest one of the
  // same run without the event; the threshold passes.
  EXPECT_LE(e.torque_jump, r0.metrics.max_torque_jump);
  const Check* c = FindCheck(r, "max_event_torque_jump");
  ASSERT_NE(c, nullptr);
  EXPECT_TRUE(c->pass);
  // The log: the `event` column steps from 0 to 1 at the first row at or after t = 1.8 s;
  // summary.json lists the event.
  std::ifstream csv(r.csv_path);
  std::string header, line;
  std::getline(csv, header);
  std::vector<std::string> names;
  std::stringstream hs(header);
  for (std::string n; std::getline(hs, n, ',');) names.push_back(n);
  const auto col = std::find(names.begin(), names.end(), "event") - names.begin();
  ASSERT_LT(col, static_cast<long>(names.size()));
  int rows = 0;
  while (std::getline(csv, line)) {
    std::stringstream ls(line);
    std::string v;
    double t = 0.0, ev = -1.0;
    for (long i = 0; std::getline(ls, v, ','); ++i) {
      if (i == 0) t = std::stod(v);
      if (i == col) ev = std::stod(v);
    }
    EXPECT_EQ(ev, t < 1.8 - 1e-9 ? 0.0 : 1.0) << "t = " << t;
    ++rows;
  }
  EXPECT_EQ(rows, r.csv_rows);
  std::ifstream js(r.summary_path);
  const std::string summary((std::istreambuf_iterator<char>(js)), std::istreambuf_iterator<char>());
  ExpectContains(summary, "\"events\": [");
  ExpectContains(summary, "\"change\": \"stiffness [1600 1600 1600 400 400 400] over 0.2 s\"");
  fs::remove_all(out);
}

TEST(Events, AStiffnessStepFailsTheEventTorqueJump) {
  // The same change over one tick: what the ramp avoids, and the threshold catches.
  const RunResult r = RunScenario(
      Load(kWall + "events:\n  - {t: 1.8, ramp_time: 0.00025, stiffness: [1600, 1600, 1600, 400, "
                   "400, 400]}\nthresholds: {max_event_torque_jump: 0.25}\n"));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_GT(r.events[0].torque_jump, 10.0 * r.events[0].torque_jump_before);
  EXPECT_GT(r.events[0].torque_jump, 1.0);
  const Check* c = FindCheck(r, "max_event_torque_jump");
  ASSERT_NE(c, nullptr);
  EXPECT_FALSE(c->pass);
  EXPECT_FALSE(r.passed());
}

TEST(Events, AtTheFirstAndTheLastTickAndTwoOnOneTick) {
  const RunResult r =
      RunScenario(Load(kWall + "events:\n  - {t: 0.0, nullspace_stiffness: 20}\n"
                               "  - {t: 2.4, stiffness: [1000, 1000, 1000, 300, 300, 300]}\n"
                               "  - {t: 2.4, tank: off}\n"));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.events.size(), 3u);
  for (const EventOutcome& e : r.events) {
    EXPECT_TRUE(e.applied) << e.index;
    EXPECT_NEAR(e.tick_time, e.t, 1e-9) << e.index;
    EXPECT_TRUE(std::isfinite(e.torque_jump)) << e.index;
  }
  EXPECT_TRUE(std::isnan(r.events[0].torque_jump_before));  // nothing before t = 0
  // t between two ticks: the next one; beyond the last tick: refused.
  const RunResult r2 = RunScenario(Load(kWall + "events:\n  - {t: 1.00011, tank: off}\n"));
  EXPECT_NEAR(r2.events[0].tick_time, 1.00025, 1e-9);
  std::string longer = kWall;
  longer.replace(longer.find("duration: 2.4"), 13, "duration: 2.4001");
  ExpectContains(CheckError(longer + "events:\n  - {t: 2.4001, tank: off}\n"),
                 "events[0].t: 2.4001 s falls after the last control tick (2.4 s)");
}

TEST(Events, AWrenchAppearsAndDisappears) {
  // 10 N along -x at the TCP from 0.5 s to 1.0 s (free space, holding the start pose).
  const std::string hold =
      "name: w\nduration: 1.5\ntrajectory: {kind: hold}\ncontroller: {observer_kind: p}\n";
  const RunResult r =
      RunScenario(Load(hold + "events:\n  - {t: 0.5, wrench: [-10, 0, 0, 0, 0, 0]}\n"
                              "  - {t: 1.0, wrench: [0, 0, 0, 0, 0, 0]}\n"));
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_NEAR(r.metrics.max_contact_force, 10.0, 1e-9);  // |F_ext| on the TCP
  // The impedance yields about F / K = 10 N / 800 N/m = 12.5 mm while it acts.
  EXPECT_GT(r.metrics.max_position_error, 0.008);
  EXPECT_LT(r.metrics.max_position_error, 0.02);
  EXPECT_LT(r.metrics.final_position_error, 0.002);  // gone: back at the pose
  for (const EventOutcome& e : r.events) EXPECT_TRUE(e.applied);
  ExpectContains(CheckError(hold + "events:\n  - {t: 0.5, wrench: [1, 2, 3]}\n"),
                 "events[0].wrench: needs 6 values");
}

}  // namespace
}  // namespace orbitank
