#include "report_table.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include "orbitank/common/atomic_file.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/scenario/run_summary.hpp"

namespace orbitank::report {

namespace fs = std::filesystem;

namespace {

constexpr double kDeg = 180.0 / M_PI;

std::string Fmt(double v, double scale, int prec) { return FormatFixed(v, scale, prec); }

/// Ticks in the exceptional states, as "sat / sing / empty / deficit / hold / limit" (a clean
/// run: all 0; docs/scenarios.md, "Verdict").
std::string StatusTicks(const RunResult& r) {
  const StatusCounts& c = r.status_counts;
  return std::to_string(c.saturated) + " / " + std::to_string(c.singular) + " / " +
         std::to_string(c.tank_empty) + " / " + std::to_string(c.tank_deficit) + " / " +
         std::to_string(c.bad_input) + " / " + std::to_string(c.joint_limit);
}

}  // namespace

const std::vector<Column>& MetricColumns() {
  using R = const RunResult&;
  static const std::vector<Column> columns = {
      {"max pos. err [mm]", [](R r) { return Fmt(r.metrics.max_position_error, 1e3, 2); }},
      {"RMS pos. err [mm]", [](R r) { return Fmt(r.metrics.rms_position_error, 1e3, 2); }},
      {"max orient. err [deg]", [](R r) { return Fmt(r.metrics.max_orientation_error, kDeg, 3); }},
      {"overshoot [%]", [](R r) { return Fmt(r.metrics.overshoot, 100.0, 1); }},
      {"settling 2% [s]", [](R r) { return Fmt(r.metrics.settling_time, 1.0, 2); }},
      {"min T [J]", [](R r) { return Fmt(r.metrics.min_tank_energy, 1.0, 3); }},
      // Worst-interval margins (docs/controllers.md, "Passivity margins of a run").
      {"interval margin V1 [J]", [](R r) { return Fmt(r.passivity.ctrl_interval, 1.0, 4); }},
      {"V1 + loop port [J]", [](R r) { return Fmt(r.passivity.ctrl_interval_loop, 1.0, 4); }},
      {"true-energy margin [J]", [](R r) { return Fmt(r.passivity.true_energy, 1.0, 4); }},
      // The verdict's margin: the same with the named ports that generate outside every storage
      // (passivity_margin.hpp), and each port's work over that margin's own worst interval (the
      // run totals are in summary.json).
      {"true + ports [J]", [](R r) { return Fmt(r.passivity.true_energy_explained, 1.0, 4); }},
      {"ports in it: loop / base / null [J]",
       [](R r) {
         const PassivityMargins& p = r.passivity;
         return Fmt(p.explained_loop, 1.0, 4) + " / " + Fmt(p.explained_base, 1.0, 4) + " / " +
                Fmt(p.explained_nullspace, 1.0, 4);
       }},
      {"max abs(u) [Nm]", [](R r) { return Fmt(r.metrics.max_motor_torque, 1.0, 1); }},
      {"max abs(tau) [Nm]", [](R r) { return Fmt(r.metrics.max_link_torque, 1.0, 1); }},
      {"max du/tick [Nm]", [](R r) { return Fmt(r.metrics.max_torque_jump, 1.0, 3); }},
      {"base drift [deg]", [](R r) { return Fmt(r.metrics.base_attitude_drift, kDeg, 3); }},
      {"max contact force [N]", [](R r) { return Fmt(r.metrics.max_contact_force, 1.0, 1); }},
      {"ticks sat/sing/empty/deficit/hold/limit", StatusTicks},
      {"ctrl time mean/max [us]",
       [](R r) {
         return Fmt(r.metrics.compute_time_mean, 1e6, 1) + " / " +
                Fmt(r.metrics.compute_time_max, 1e6, 0);
       }},
  };
  return columns;
}

std::string FailedChecks(const RunResult& r) {
  std::string o;
  for (const auto& c : r.checks) {
    if (c.pass) continue;
    o += (o.empty() ? "" : "; ") + c.metric + " = " + Fmt(c.value, 1.0, 6) + " (limit " + c.op +
         " " + Fmt(c.limit, 1.0, 6) + ")";
  }
  return o;
}

std::string PaperStatement(const Scenario& s) {
  if (s.figure.find('3') != std::string::npos)
    return "Fig. 3: step response, 'the proposed controller can damp oscillations of the "
           "Cartesian position quite well' (D_xi = 0.7: a 2nd-order mode gives 4.6 % overshoot)";
  if (s.figure.find('4') != std::string::npos || s.figure.find('5') != std::string::npos)
    return "Figs. 4/5: point-to-point trajectory, 'position errors in the order of magnitude of "
           "1cm'";
  return "";
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<')
      o += "&lt;";
    else if (c == '>')
      o += "&gt;";
    else if (c == '&')
      o += "&amp;";
    else if (c == '"')
      o += "&quot;";
    else
      o += c;
  }
  return o;
}

std::string RelPath(const std::string& path, const std::string& root) {
  std::error_code ec;
  const fs::path r = fs::relative(path, root, ec);
  return ec ? path : r.string();
}

void WriteFile(const std::string& path, const std::string& text) {
  WriteFileAtomically(path, text);
}

}  // namespace orbitank::report
