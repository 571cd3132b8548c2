// Every built-in scenario (every variant) runs to completion and meets its own thresholds;
// interrupted and diverged runs stop cleanly and leave a valid truncated CSV; the resolved
// scenario reproduces a run exactly. (The report: tests/report/report_test.cpp.)
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

std::string Describe(const RunResult& r) {
  std::ostringstream o;
  o << r.scenario.full_name() << ": " << ToString(r.status) << " " << r.message << "; "
    << MetricsLine(r);
  for (const auto& c : r.checks)
    if (!c.pass)
      o << "\n  failed: " << c.metric << " = " << c.value << " (limit " << c.op << " " << c.limit
        << ")";
  return o.str();
}

class BuiltinScenario : public ::testing::TestWithParam<std::string> {};

// The metrics of every built-in run, pinned (tests/data/golden_metrics.txt). A refactoring must
// reproduce them to 1e-9 relative; a deliberate change of behaviour regenerates the file with
// ORBITANK_WRITE_GOLDEN=1 and says why in its commit. Timings are not pinned.
std::vector<std::pair<const char*, double>> PinnedValues(const RunResult& r) {
  const Metrics& m = r.metrics;
  return {{"max_position_error", m.max_position_error},
          {"rms_position_error", m.rms_position_error},
          {"final_position_error", m.final_position_error},
          {"max_orientation_error", m.max_orientation_error},
          {"rms_orientation_error", m.rms_orientation_error},
          {"overshoot", m.overshoot},
          {"settling_time", m.settling_time},
          {"rise_time", m.rise_time},
          {"min_tank_energy", m.min_tank_energy},
          {"final_tank_energy", m.final_tank_energy},
          {"passivity_margin", m.passivity_margin},
          {"max_motor_torque", m.max_motor_torque},
          {"max_link_torque", m.max_link_torque},
          {"max_torque_jump", m.max_torque_jump},
          {"max_torque_ripple", m.max_torque_ripple},
          {"base_attitude_drift", m.base_attitude_drift},
          {"base_position_drift", m.base_position_drift},
          {"max_contact_force", m.max_contact_force},
          {"simulated_time", m.simulated_time},
          {"trajectory_stretch", r.trajectory_stretch}};
}

const fs::path kGolden = fs::path(ORBITANK_SOURCE_DIR) / "tests" / "data" / "golden_metrics.txt";

std::map<std::string, double> ReadGolden() {
  std::map<std::string, double> out;
  std::ifstream in(kGolden);
  std::string key, value;
  while (in >> key >> value) out[key] = std::strtod(value.c_str(), nullptr);
  return out;
}

void CheckOrWriteGolden(const RunResult& r) {
  const bool write = std::getenv("ORBITANK_WRITE_GOLDEN") != nullptr;
  static const std::map<std::string, double> golden =
      write ? std::map<std::string, double>() : ReadGolden();
  for (const auto& [metric, value] : PinnedValues(r)) {
    const std::string key = r.scenario.full_name() + ":" + metric;
    if (write) {
      std::ofstream(kGolden, std::ios::app) << key << " " << std::setprecision(17) << value << "\n";
      continue;
    }
    const auto it = golden.find(key);
    ASSERT_NE(it, golden.end()) << key << " is not in " << kGolden;
    if (std::isnan(it->second)) {
      EXPECT_TRUE(std::isnan(value)) << key;
    } else {
      EXPECT_NEAR(value, it->second, 1e-9 * std::max(1e-12, std::abs(it->second))) << key;
    }
  }
}

TEST_P(BuiltinScenario, RunsAndMeetsItsThresholds) {
  for (const Scenario& s : LoadBuiltinScenario(GetParam())) {
    const RunResult r = RunScenario(s);  // no output folder: metrics only
    CheckOrWriteGolden(r);
    EXPECT_EQ(r.status, RunStatus::kCompleted) << Describe(r);
    EXPECT_NEAR(r.metrics.simulated_time, s.duration, 1e-9) << Describe(r);
    EXPECT_TRUE(r.all_checks_pass()) << Describe(r);
    EXPECT_FALSE(r.checks.empty()) << s.full_name() << " has no thresholds";
    EXPECT_TRUE(std::isfinite(r.metrics.max_motor_torque));
    // No torque oscillation above 0.05 Nm RMS (tau high-passed above 20 Hz; the 55 Hz ripple of
    // joint 4 with the printed K_S was 0.35 Nm) in any run, except the runs built to show an
    // instability (expect_unstable) and the known exceedances below, each with its
    // measured value: steps and contacts excite the torque loops (transients, not a sustained
    // oscillation). position_heavy_soft (0.054 Nm) and near_limit_position (0.063 Nm) had joints
    // the path does not move hunting at 10-20 Hz around zero speed, the observer against the
    // Coulomb torque's sign flips, until the standstill hold became per joint (0.038 / 0.007 Nm,
    // docs/controllers.md "Standstill").
    static const std::map<std::string, double> known = {
        {"tank_depletion/large_tank", 1.7},
        {"tank_depletion/small_tank", 1.7},
        {"step_response/pi_observer", 0.3},
        {"step_response/table1_printed", 0.3},
        {"step_response/multi_rate", 0.3},
        {"step_response/all_4khz", 0.3},
        {"mass_ratio/law27_40kg", 0.3},  // the 5 cm step of step_response, 0.08-0.24 Nm
        {"mass_ratio/law36_40kg", 0.3},
        {"mass_ratio/law27_100kg", 0.3},
        {"mass_ratio/law36_100kg", 0.3},
        {"mass_ratio/law27_300kg", 0.3},
        {"mass_ratio/law36_300kg", 0.3},
        {"mass_ratio/law27_800kg", 0.3},
        {"mass_ratio/law36_800kg", 0.3},
        {"delay_sweep/position_4", 0.4},
        {"interaction/wall_tank", 0.07},
        {"interaction/wall_no_tank", 0.07},
        {"events/stiffness_under_contact", 0.08},  // the wall contact of interaction/wall_*
        {"faults/lock3_impedance", 0.08},          // the brake stops motor 3 at once: 0.075 Nm
        // The safe hold damps the motors, not the links: their elastic swing against the
        // stopped motors rings on (1.93 Nm, docs/controllers.md#supervisor).
        {"faults/limp5_impedance", 2.0}};
    if (!s.thresholds.expect_unstable) {
      const auto it = known.find(s.full_name());
      EXPECT_LE(r.metrics.max_torque_ripple, it == known.end() ? 0.05 : it->second) << Describe(r);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(All, BuiltinScenario, ::testing::ValuesIn(BuiltinScenarioNames()),
                         [](const ::testing::TestParamInfo<std::string>& p) { return p.param; });

// The high-accuracy mode (issue 11): point_to_point in position mode within 0.1 mm during the
// motion and 0.01 mm at rest 1 s after it (the motion ends at 5.5 s), clearly more accurate
// than the impedance mode; and stable over the accepted bandwidths 1-5 Hz (the former
// link-side loop diverged at 5 Hz: 324 mm).
TEST(PositionMode, PointToPointTenthOfAMillimetreMovingHundredthAtRest) {
  const auto runs = LoadBuiltinScenario("point_to_point", {"duration=6.5"});
  double imp = 0.0, pos = -1.0;
  for (const Scenario& s : runs) {
    const RunResult r = RunScenario(s);
    ASSERT_EQ(r.status, RunStatus::kCompleted) << Describe(r);
    if (s.variant == "impedance") imp = r.metrics.max_position_error;
    if (s.variant != "position") continue;
    pos = r.metrics.max_position_error;
    EXPECT_LE(r.metrics.max_position_error, 1e-4) << Describe(r);
    EXPECT_LE(r.metrics.final_position_error, 1e-5) << Describe(r);
  }
  ASSERT_GE(pos, 0.0);
  EXPECT_LT(5.0 * pos, imp);
}

TEST(PositionMode, BandwidthsOneToFiveHertzAreStable) {
  for (int f = 1; f <= 5; ++f) {
    const auto runs = LoadBuiltinScenario(
        "point_to_point",
        {"duration=6.5", "controller.position_bandwidth_hz=" + std::to_string(f)});
    for (const Scenario& s : runs) {
      if (s.variant != "position") continue;
      const RunResult r = RunScenario(s);
      ASSERT_EQ(r.status, RunStatus::kCompleted) << Describe(r);
      EXPECT_LT(r.metrics.max_position_error, 1e-3) << f << " Hz: " << Describe(r);
      EXPECT_LT(r.metrics.max_torque_ripple, 0.05) << f << " Hz: " << Describe(r);
    }
  }
}

// A light base (10-30 kg against the 800 kg servicer) with the default law (36): the position
// loop's feed-forward and design use the plant's joint inertia M_sigma (22), not the law's
// fixed-base M + B_theta. With the latter the feed-forward M ddq_d of the IK's base-reaction
// term overcompensated the base's reaction: 10.3 mm and 320 Nm saturation at 20 kg.
TEST(PositionMode, LightBaseWithLaw36TracksWithinTheAccuracyLevel) {
  for (const char* mass : {"10", "20", "30"}) {
    const auto runs = LoadBuiltinScenario("point_to_point",
                                          {"duration=6.5", std::string("model.base_mass=") + mass});
    for (const Scenario& s : runs) {
      if (s.variant != "position") continue;
      const RunResult r = RunScenario(s);
      ASSERT_EQ(r.status, RunStatus::kCompleted) << mass << " kg: " << Describe(r);
      EXPECT_LT(r.metrics.max_position_error, 2e-4) << mass << " kg: " << Describe(r);
      EXPECT_LT(r.metrics.max_motor_torque, 30.0) << mass << " kg: " << Describe(r);
    }
  }
}

/// A short free-motion scenario for the mechanics tests.
Scenario Short(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"duration=0.6", "trajectory.start=0.1", "trajectory.duration=0.5",
                                  "trajectory.position=[0, 0.01, 0]"};
  all.insert(all.end(), sets.begin(), sets.end());
  return LoadScenarioString("name: short\n", "short.yaml", "", all).front();
}

// A joint locked at mid-path of point_to_point (faults/lock3_impedance, t = 3 s): the 6 remaining
// joints still reach the goal in impedance mode, as position mode does (docs/results.md
// #joint-lock-study). Before, (23) with the singularity-damped Lambda of the 6-joint task was no
// projector and the posture torque held the TCP off: 51.7 mm (joint 2), 19.4 mm (5), 37.4 mm (7).
TEST(JointLock, ImpedanceModeKeepsTheTaskWithTheSixRemainingJoints) {
  for (const int joint : {2, 5, 7}) {
    const std::string fault =
        "faults=[{kind: lock, joint: " + std::to_string(joint) + ", start: 3.0}]";
    for (const Scenario& s : LoadBuiltinScenario("faults", {fault})) {
      if (s.variant != "lock3_impedance") continue;
      const RunResult r = RunScenario(s);
      ASSERT_EQ(r.status, RunStatus::kCompleted) << Describe(r);
      EXPECT_LT(r.metrics.final_position_error, 1e-3) << "joint " << joint << ": " << Describe(r);
    }
  }
}

std::vector<std::string> Lines(const std::string& path) {
  std::ifstream in(path);
  std::vector<std::string> out;
  for (std::string l; std::getline(in, l);) out.push_back(l);
  return out;
}

TEST(Runner, WritesCsvSummaryAndResolvedScenario) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "files";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r = RunScenario(Short(), opt);
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const auto lines = Lines(r.csv_path);
  // 0.6 s at the default 100 Hz: rows at t = 0, 0.01, ..., 0.6 plus the header.
  ASSERT_EQ(lines.size(), 62u);
  EXPECT_EQ(static_cast<long>(lines.size()) - 1, r.csv_rows);
  const auto count = [](const std::string& l) { return std::count(l.begin(), l.end(), ',') + 1; };
  for (const auto& l : lines) ASSERT_EQ(count(l), count(lines[0]));
  for (const char* col :
       {"t,", "p_des_x", "e_p_x", "theta_7", "tau_1", "u_7", "tau_f_hat_1", "tank_T", "tank_inflow",
        "F_ext_fx", "base_quat_w", "V1_kinetic", "passivity_margin", "E_balance_residual"})
    EXPECT_NE(lines[0].find(col), std::string::npos) << col;
  EXPECT_EQ(lines.back().substr(0, 4), "0.6,");
  std::ifstream js(r.summary_path);
  std::stringstream ss;
  ss << js.rdbuf();
  EXPECT_NE(ss.str().find("\"status\": \"completed\""), std::string::npos);
  EXPECT_NE(ss.str().find("\"max_position_error\": "), std::string::npos);
  // The resolved scenario reproduces the run exactly.
  const Scenario again = LoadScenarioFile(r.scenario_path).front();
  const RunResult r2 = RunScenario(again);
  EXPECT_EQ(r2.metrics.max_position_error, r.metrics.max_position_error);
  EXPECT_EQ(r2.metrics.max_motor_torque, r.metrics.max_motor_torque);
  EXPECT_EQ(r2.metrics.passivity_margin, r.metrics.passivity_margin);
}

// The log's columns are pinned (tests/data/timeseries_header.txt, the header of the 7-joint
// built-in robot written before the runner talked to controllers through their telemetry).
TEST(Runner, CsvHeaderIsPinned) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "header";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r =
      RunScenario(Short({"duration=0.01", "thresholds.allow_unexecutable_motion=true"}), opt);
  const auto pinned =
      Lines((fs::path(ORBITANK_SOURCE_DIR) / "tests" / "data" / "timeseries_header.txt").string());
  ASSERT_EQ(pinned.size(), 1u);
  EXPECT_EQ(Lines(r.csv_path).front(), pinned.front());
}

/// Significant digits of a CSV number ("-1.23456e-05" -> 6, "0.5" -> 1, "0" -> 0).
int Digits(const std::string& v) {
  const std::string mantissa = v.substr(0, v.find_first_of("eE"));
  std::string d;
  for (char c : mantissa)
    if (std::isdigit(static_cast<unsigned char>(c))) d += c;
  const auto first = d.find_first_not_of('0');
  return first == std::string::npos ? 0 : static_cast<int>(d.size() - first);
}

// The compact log: 6 significant digits, 9 for the poses, theta and the errors (the replay, the
// deflection theta - q and the error metrics need them). The old log had 9 everywhere.
TEST(Runner, LogDigitsPerColumn) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "digits";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir.string();
  const RunResult r = RunScenario(Short(), opt);
  const auto lines = Lines(r.csv_path);
  const auto split = [](const std::string& l) {
    std::vector<std::string> out;
    std::stringstream ss(l);
    for (std::string x; std::getline(ss, x, ',');) out.push_back(x);
    return out;
  };
  const auto header = split(lines.front());
  std::map<std::string, int> most;  // the most digits of each column over the run
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const auto v = split(lines[i]);
    ASSERT_EQ(v.size(), header.size());
    for (std::size_t c = 0; c < v.size(); ++c)
      most[header[c]] = std::max(most[header[c]], Digits(v[c]));
  }
  for (const char* c : {"p_x", "quat_w", "p_des_y", "e_p_norm", "e_rot_z", "q_1", "theta_7",
                        "base_p_z", "base_quat_x"})
    EXPECT_EQ(most.at(c), 9) << c;
  for (const char* c : {"tau_1", "u_3", "dq_2", "tau_f_hat_4", "F_c_fz", "tank_T", "E_plant",
                        "ctrl_e_x", "passivity_margin"})
    EXPECT_EQ(most.at(c), 6) << c;
}

/// A CSV's columns by name.
std::map<std::string, std::vector<double>> ReadColumns(const std::string& path) {
  const auto lines = Lines(path);
  std::vector<std::string> names;
  std::stringstream hs(lines.front());
  for (std::string x; std::getline(hs, x, ',');) names.push_back(x);
  std::map<std::string, std::vector<double>> out;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    std::stringstream ss(lines[i]);
    std::size_t c = 0;
    for (std::string x; std::getline(ss, x, ',') && c < names.size(); ++c)
      out[names[c]].push_back(std::stod(x));
  }
  return out;
}

// The momentum of the free-floating robot is conserved without an external wrench while the arm
// moves the base; K_c(q0) of the nominal gains is Table 2's K_d (800 N/m, 200 Nm/rad) and its
// principal values move with Lambda(q) afterwards; the floating target's pose is logged only
// where there is one.
TEST(Runner, MomentumStiffnessAndTargetColumns) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "momentum";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = (dir / "short").string();
  const RunResult r = RunScenario(Short(), opt);
  auto c = ReadColumns(r.csv_path);
  for (const char* k : {"momentum_x", "angular_momentum_z", "Kc_trans_1", "Kc_rot_3"})
    ASSERT_EQ(c.count(k), 1u) << k;
  double h = 0.0, base = 0.0;
  for (std::size_t i = 0; i < c["t"].size(); ++i) {
    for (const char* a : {"x", "y", "z"}) {
      h = std::max({h, std::abs(c[std::string("momentum_") + a][i]),
                    std::abs(c[std::string("angular_momentum_") + a][i])});
      base = std::max(
          base, std::abs(c[std::string("base_p_") + a][i] - c[std::string("base_p_") + a][0]));
    }
  }
  EXPECT_GT(base, 1e-6);  // the base moves...
  EXPECT_LT(h, 1e-9);     // ...and the momentum stays
  for (const char* k : {"Kc_trans_1", "Kc_trans_2", "Kc_trans_3"})
    EXPECT_NEAR(c[k].front(), 800.0, 1e-3) << k;
  for (const char* k : {"Kc_rot_1", "Kc_rot_2", "Kc_rot_3"})
    EXPECT_NEAR(c[k].front(), 200.0, 1e-3) << k;
  EXPECT_LE(c["Kc_trans_1"].back(), c["Kc_trans_2"].back());  // ascending
  EXPECT_LE(c["Kc_trans_2"].back(), c["Kc_trans_3"].back());
  EXPECT_GT(c["Kc_trans_3"].back() - c["Kc_trans_1"].back(), 1.0);  // Lambda(q) moved
  EXPECT_EQ(c.count("target_p_x"), 0u);

  opt.out_dir = (dir / "target").string();
  Scenario target = LoadScenario("interaction/target_tank",
                                 {"duration=0.05", "thresholds.allow_unexecutable_motion=true"})
                        .front();
  const RunResult t = RunScenario(target, opt);
  c = ReadColumns(t.csv_path);
  for (const char* k : {"target_p_x", "target_p_y", "target_p_z", "target_quat_x", "target_quat_y",
                        "target_quat_z", "target_quat_w"})
    ASSERT_EQ(c.count(k), 1u) << k;
  double norm2 = 0.0;
  for (const char* k : {"target_quat_x", "target_quat_y", "target_quat_z", "target_quat_w"})
    norm2 += c[k][0] * c[k][0];
  EXPECT_NEAR(norm2, 1.0, 1e-8);
}

// The units sidecar names every column of the log, in order, each with a unit; the full-rate log
// (every 4 kHz tick) has the same metrics as the default 100 Hz one.
TEST(Runner, UnitsSidecarAndFullRateLog) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "units";
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = (dir / "default").string();
  const RunResult r = RunScenario(Short(), opt);
  const auto header = Lines(r.csv_path).front();
  const auto units = Lines((dir / "default" / "timeseries_units.csv").string());
  ASSERT_GT(units.size(), 100u);
  EXPECT_EQ(units.front(), "column,unit");
  std::string names;
  for (std::size_t i = 1; i < units.size(); ++i) {
    const auto comma = units[i].find(',');
    ASSERT_NE(comma, std::string::npos) << units[i];
    EXPECT_LT(comma + 1, units[i].size()) << "no unit for " << units[i];
    if (i > 1) names += ',';
    names.append(units[i], 0, comma);
  }
  EXPECT_EQ(names, header);
  for (const char* u : {"t,s", "e_p_x,m", "dq_3,rad/s", "tau_7,Nm", "F_ext_tz,Nm", "tank_T,J",
                        "tank_inflow,W", "ctrl_e_rx,rad", "ctrl_edot_y,m/s", "compute_us,us"})
    EXPECT_NE(std::find(units.begin(), units.end(), u), units.end()) << u;

  opt.out_dir = (dir / "full").string();
  const RunResult full = RunScenario(Short({"output.log_rate_hz=4000"}), opt);
  EXPECT_EQ(Lines(full.csv_path).size(), 2402u);  // 0.6 s at 4 kHz + the header
  EXPECT_EQ(full.metrics.max_position_error, r.metrics.max_position_error);
  EXPECT_EQ(full.metrics.passivity_margin, r.metrics.passivity_margin);
  EXPECT_EQ(full.metrics.max_torque_ripple, r.metrics.max_torque_ripple);
  // A duration that is no multiple of the log's period still ends with its last tick.
  opt.out_dir = (dir / "odd").string();
  const RunResult odd = RunScenario(Short({"duration=0.605"}), opt);
  const auto odd_lines = Lines(odd.csv_path);
  ASSERT_EQ(odd_lines.size(), 63u);  // t = 0, 0.01, ..., 0.6 and 0.605, plus the header
  EXPECT_EQ(odd_lines.back().substr(0, 6), "0.605,");
}

TEST(Runner, InterruptLeavesAValidTruncatedCsv) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_runner_test" / "interrupt";
  fs::remove_all(dir);
  std::atomic<bool> stop{false};
  RunOptions opt;
  opt.out_dir = dir.string();
  opt.interrupt = &stop;
  opt.progress = [&](const RunProgress& p) {
    if (p.t >= 0.25) stop.store(true);
  };
  // Every tick logged: the interruption falls between many complete rows.
  const RunResult r = RunScenario(Short({"duration=5", "output.log_rate_hz=4000"}), opt);
  EXPECT_EQ(r.status, RunStatus::kInterrupted);
  EXPECT_NE(r.message.find("interrupted"), std::string::npos);
  EXPECT_LT(r.metrics.simulated_time, 1.0);
  const auto lines = Lines(r.csv_path);
  ASSERT_GT(lines.size(), 100u);
  const auto commas = std::count(lines[0].begin(), lines[0].end(), ',');
  for (const auto& l : lines) ASSERT_EQ(std::count(l.begin(), l.end(), ','), commas);
  EXPECT_FALSE(r.passed());
}

TEST(Runner, DivergenceStopsCleanly) {
  // A plant that calls any joint deflection above 1 micro-radian a divergence.
  const RunResult r = RunScenario(Short(
      {"plant.max_deflection=1e-6", "trajectory.kind=step", "trajectory.position=[0, 0.05, 0]"}));
  EXPECT_EQ(r.status, RunStatus::kDiverged);
  EXPECT_NE(r.message.find("plant"), std::string::npos) << r.message;
  EXPECT_LT(r.metrics.simulated_time, 0.6);
}

TEST(Runner, ConfigurationErrorsNameTheKey) {
  try {
    RunScenario(Short({"controller.k_t=[1, 2, 3]"}));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("controller.k_t: 3 values given, the robot has 7 joints"),
              std::string::npos)
        << e.what();
  }
  try {
    RunScenario(Short({"model.q_init=[0, 0, 0, 0, 0, 0, 9]"}));
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("model.q_init"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace orbitank
