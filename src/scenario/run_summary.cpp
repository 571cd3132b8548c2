#include "orbitank/scenario/run_summary.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <sstream>

#include "orbitank/common/json_text.hpp"
#include "orbitank/scenario/verdict.hpp"

namespace orbitank {

namespace fs = std::filesystem;

namespace {

std::string Json(double v) { return JsonNumber(v, 9); }

/// The timed events and what the run measured around each (event_outcome.hpp).
std::string EventsJson(const std::vector<EventOutcome>& events) {
  std::ostringstream o;
  o << "  \"events\": [";
  for (std::size_t i = 0; i < events.size(); ++i) {
    const EventOutcome& e = events[i];
    o << (i ? ",\n" : "\n") << "    {\"index\": " << e.index << ", \"t\": " << Json(e.t)
      << ", \"change\": " << JsonString(e.change)
      << ", \"applied\": " << (e.applied ? "true" : "false")
      << ", \"tick_time\": " << Json(e.tick_time) << ", \"window\": " << Json(e.window)
      << ", \"torque_jump\": " << Json(e.torque_jump)
      << ", \"torque_jump_before\": " << Json(e.torque_jump_before)
      << ", \"tcp_error\": " << Json(e.tcp_error) << ", \"tcp_jump\": " << Json(e.tcp_jump) << "}";
  }
  o << (events.empty() ? "],\n" : "\n  ],\n");
  return o.str();
}

}  // namespace

std::string FormatFixed(double v, double scale, int precision) {
  if (!std::isfinite(v)) return "-";
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", precision, v * scale);
  return b;
}

std::string Verdict(const RunResult& r) {
  if (r.passed()) return r.scenario.thresholds.expect_unstable ? "UNSTABLE (expected)" : "PASS";
  if (!r.output_error.empty()) return "WRITE ERROR";
  return r.status == RunStatus::kCompleted ? "FAIL" : ToString(r.status);
}

std::string VerdictTally(const std::vector<RunResult>& runs) {
  std::size_t passed = 0, unstable = 0;
  for (const auto& r : runs) {
    if (!r.passed()) continue;
    ++(r.scenario.thresholds.expect_unstable ? unstable : passed);
  }
  std::ostringstream o;
  o << runs.size() << " runs, " << passed << " passed, ";
  if (unstable) o << unstable << " unstable as expected, ";
  o << (runs.size() - passed - unstable) << " failed";
  return o.str();
}

std::string MetricsLine(const RunResult& r) {
  const Metrics& m = r.metrics;
  constexpr double kDeg = 180.0 / M_PI;
  std::ostringstream o;
  o << "max|e_p| " << FormatFixed(m.max_position_error, 1e3, 2) << " mm, rms "
    << FormatFixed(m.rms_position_error, 1e3, 2) << " mm, max|e_o| "
    << FormatFixed(m.max_orientation_error, kDeg, 3) << " deg";
  if (std::isfinite(m.overshoot))
    o << ", overshoot " << FormatFixed(m.overshoot, 100.0, 1) << " %, settling "
      << FormatFixed(m.settling_time, 1.0, 2) << " s";
  if (std::isfinite(m.min_tank_energy))
    o << ", min T " << FormatFixed(m.min_tank_energy, 1.0, 3) << " J";
  const PassivityMargins& p = r.passivity;
  if (std::isfinite(p.ctrl_interval))  // worst intervals (passivity_margin.hpp)
    o << ", margin V1 " << FormatFixed(p.ctrl_interval, 1.0, 4) << " J, true "
      << FormatFixed(p.true_energy, 1.0, 4) << " J, with ports "
      << FormatFixed(p.true_energy_explained, 1.0, 4) << " J";
  o << ", max|u| " << FormatFixed(m.max_motor_torque, 1.0, 1) << " Nm, base "
    << FormatFixed(m.base_attitude_drift, kDeg, 3) << " deg, "
    << FormatFixed(m.compute_time_mean, 1e6, 1) << " us/step";
  return o.str();
}

std::string VerdictJson(const PassivityMargins& p, const StatusCounts& c) {
  std::ostringstream o;
  o << "  \"passivity\": {\n"
    << "    \"interval_margin\": " << Json(p.ctrl_interval) << ",\n"
    << "    \"interval_margin_from\": " << Json(p.ctrl_interval_t1) << ",\n"
    << "    \"interval_margin_to\": " << Json(p.ctrl_interval_t2) << ",\n"
    << "    \"interval_margin_torque_loop_port\": " << Json(p.ctrl_interval_loop) << ",\n"
    << "    \"torque_loop_work\": " << Json(p.torque_loop_work) << ",\n"
    << "    \"true_energy_margin\": " << Json(p.true_energy) << ",\n"
    << "    \"true_energy_margin_from\": " << Json(p.true_energy_t1) << ",\n"
    << "    \"true_energy_margin_to\": " << Json(p.true_energy_t2) << ",\n"
    << "    \"true_energy_margin_explained\": " << Json(p.true_energy_explained) << ",\n"
    << "    \"true_energy_margin_explained_from\": " << Json(p.true_energy_explained_t1) << ",\n"
    << "    \"true_energy_margin_explained_to\": " << Json(p.true_energy_explained_t2) << ",\n"
    << "    \"ports_over_the_interval\": {\"torque_loop\": " << Json(p.explained_loop)
    << ", \"base_reaction\": " << Json(p.explained_base)
    << ", \"nullspace\": " << Json(p.explained_nullspace) << "},\n"
    << "    \"port_generation\": {\"torque_loop\": " << Json(p.generation_loop)
    << ", \"base_reaction\": " << Json(p.generation_base)
    << ", \"nullspace\": " << Json(p.generation_nullspace) << "},\n"
    << "    \"true_energy_margin_judged\": " << Json(JudgedTrueEnergyMargin(p)) << ",\n"
    << "    \"base_reaction_work\": " << Json(p.base_reaction_work) << ",\n"
    << "    \"feedforward_base_work\": " << Json(p.feedforward_base_work) << ",\n"
    << "    \"nullspace_work\": " << Json(p.nullspace_work) << ",\n"
    << "    \"reference_work\": " << Json(p.reference_work) << ",\n"
    << "    \"energy_balance_residual\": " << Json(p.energy_balance_residual) << "\n"
    << "  },\n";
  o << "  \"status_counts\": {\"ticks\": " << c.ticks << ", \"saturated\": " << c.saturated
    << ", \"singular\": " << c.singular << ", \"bad_input_hold\": " << c.bad_input
    << ", \"tank_empty\": " << c.tank_empty << ", \"tank_deficit\": " << c.tank_deficit
    << ", \"joint_limit\": " << c.joint_limit << ", \"non_finite\": " << c.non_finite
    << ", \"worst_joint\": " << c.worst_joint
    << ", \"worst_joint_excess\": " << Json(c.worst_joint_excess) << "},\n";
  return o.str();
}

std::string SummaryJson(const RunResult& r) {
  const Metrics& m = r.metrics;
  std::ostringstream o;
  o << "{\n";
  o << "  \"scenario\": " << JsonString(r.scenario.name) << ",\n";
  o << "  \"variant\": " << JsonString(r.scenario.variant) << ",\n";
  o << "  \"description\": " << JsonString(r.scenario.description) << ",\n";
  o << "  \"figure\": " << JsonString(r.scenario.figure) << ",\n";
  o << "  \"status\": " << JsonString(ToString(r.status)) << ",\n";
  o << "  \"truncated\": " << (r.status == RunStatus::kCompleted ? "false" : "true") << ",\n";
  o << "  \"message\": " << JsonString(r.message) << ",\n";
  o << "  \"passed\": " << (r.passed() ? "true" : "false") << ",\n";
  o << "  \"verdict\": " << JsonString(Verdict(r)) << ",\n";
  o << "  \"expect_unstable\": " << (r.scenario.thresholds.expect_unstable ? "true" : "false")
    << ",\n";
  o << "  \"output_error\": " << JsonString(r.output_error) << ",\n";
  o << "  \"duration\": " << Json(r.scenario.duration) << ",\n";
  o << "  \"wall_time\": " << Json(r.wall_time) << ",\n";
  o << "  \"trajectory_stretch\": " << Json(r.trajectory_stretch) << ",\n";
  o << "  \"motion_problem\": " << JsonString(r.motion_problem) << ",\n";
  o << "  \"plant_step\": {\"omega_max\": " << Json(r.omega_max)
    << ", \"omega_max_h\": " << Json(r.omega_max_h) << ", \"substeps\": " << r.plant_substeps
    << "},\n";
  o << "  \"warnings\": [";
  for (std::size_t i = 0; i < r.warnings.size(); ++i)
    o << (i ? ", " : "") << JsonString(r.warnings[i]);
  o << "],\n";
  o << "  \"csv_rows\": " << r.csv_rows << ",\n";
  o << "  \"metrics\": {\n";
  const std::vector<NamedMetric> rows = MetricValues(m);
  for (std::size_t i = 0; i < rows.size(); ++i)
    o << "    " << JsonString(rows[i].name) << ": " << Json(rows[i].value)
      << (i + 1 < rows.size() ? ",\n" : "\n");
  o << "  },\n" << VerdictJson(r.passivity, r.status_counts) << "  \"checks\": [";
  for (std::size_t i = 0; i < r.checks.size(); ++i) {
    const auto& c = r.checks[i];
    o << (i ? ",\n" : "\n") << "    {\"metric\": " << JsonString(c.metric)
      << ", \"op\": " << JsonString(c.op) << ", \"value\": " << Json(c.value)
      << ", \"limit\": " << Json(c.limit) << ", \"pass\": " << (c.pass ? "true" : "false") << "}";
  }
  o << (r.checks.empty() ? "],\n" : "\n  ],\n");
  o << EventsJson(r.events);
  o << "  \"files\": {\"csv\": " << JsonString(fs::path(r.csv_path).filename().string())
    << ", \"scenario\": " << JsonString(fs::path(r.scenario_path).filename().string()) << "}\n";
  o << "}\n";
  return o.str();
}

}  // namespace orbitank
