#include "orbitank/scenario/report.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

#include "orbitank/common/error.hpp"

namespace orbitank {

namespace fs = std::filesystem;

namespace {

std::string Quote(const std::string& path) {
  std::string o = "'";
  for (char c : path) o += (c == '\'') ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string ShellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string Terminal() {
  static const std::string t = [] {
    const int rc = std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1");
    return std::string(rc == 0 ? "pngcairo size 960,540 font 'sans,11' noenhanced"
                               : "png size 960,540 noenhanced");
  }();
  return t;
}

struct Series {
  std::string file;   ///< CSV
  std::string using_; ///< gnuplot using expression
  std::string title;
  std::string style = "lines lw 1.5";
  long every = 1;     ///< plot every n-th row (gnuplot parsing time)
};

struct PlotSpec {
  std::string png;      ///< file name
  std::string title, xlabel = "time [s]", ylabel;
  std::vector<Series> series;
  std::string extra;    ///< extra gnuplot commands (e.g. a horizontal line)
};

std::string Col(const std::string& name, double scale = 1.0) {
  std::ostringstream o;
  if (scale == 1.0) o << "(column(\"" << name << "\"))";
  else o << "(column(\"" << name << "\")*" << scale << ")";
  return o.str();
}
std::string XY(const std::string& y, double scale = 1.0) { return Col("t") + ":" + Col(y, scale); }

void EmitPlot(std::ostream& gp, const std::string& dir, const PlotSpec& p) {
  gp << "set output " << Quote((fs::path(dir) / p.png).string()) << "\n";
  gp << "set title " << Quote(p.title) << "\n";
  gp << "set xlabel " << Quote(p.xlabel) << "\nset ylabel " << Quote(p.ylabel) << "\n";
  gp << "unset arrow\n" << p.extra;
  gp << "plot ";
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    gp << (i ? ", \\\n     " : "") << Quote(s.file);
    if (s.every > 1) gp << " every " << s.every;
    gp << " using " << s.using_ << " with " << s.style
       << " title " << Quote(s.title);
  }
  gp << "\n";
}

/// Runs the script; returns "" or a warning.
std::string RunGnuplot(const std::string& script_path) {
  const std::string log = script_path + ".log";
  const std::string cmd = "gnuplot " + ShellQuote(script_path) + " >" + ShellQuote(log) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return "gnuplot failed on " + script_path + " (see " + log + ")";
  std::error_code ec;
  fs::remove(log, ec);
  return "";
}

const char* kHeader =
    "set datafile separator comma\nset grid\nset key outside right top\n"
    "set border lw 1\nset style data lines\n";

std::string Fmt(double v, double scale, int prec) {
  if (!std::isfinite(v)) return "-";
  char b[48];
  std::snprintf(b, sizeof(b), "%.*f", prec, v * scale);
  return b;
}

std::string RelPath(const std::string& path, const std::string& root) {
  std::error_code ec;
  const fs::path r = fs::relative(path, root, ec);
  return ec ? path : r.string();
}

void WriteFile(const std::string& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  ORBITANK_THROW_UNLESS(static_cast<bool>(out), path, ": cannot write");
  out << text;
}

bool HasEnvironment(const Scenario& s) { return !s.contacts.empty() || !s.wrenches.empty(); }

/// The plots read a decimated copy of the log (at most ~kPlotRows rows): gnuplot parses the file
/// once per curve, which for the full log costs more than the simulation.
constexpr long kPlotRows = 700;
std::string PlotDataPath(const RunResult& r) { return (fs::path(r.out_dir) / "plot_data.csv").string(); }

bool WritePlotData(const RunResult& r) {
  std::ifstream in(r.csv_path);
  std::ofstream out(PlotDataPath(r));
  if (!in || !out) return false;
  const long every = std::max(1L, r.csv_rows / kPlotRows);
  std::string line, last;
  long i = -1;
  while (std::getline(in, line)) {
    if (i < 0 || i % every == 0) out << line << "\n";
    last = (i >= 0 && i % every != 0) ? line : std::string();
    ++i;
  }
  if (!last.empty()) out << last << "\n";
  return static_cast<bool>(out);
}

}  // namespace

bool GnuplotAvailable() {
  static const bool ok = std::system("gnuplot --version >/dev/null 2>&1") == 0;
  return ok;
}

std::string WriteRunPlots(RunResult* r) {
  r->plots.clear();
  if (r->out_dir.empty() || r->csv_path.empty() || !r->scenario.output.plots) return "";
  if (!GnuplotAvailable()) return "gnuplot not found: plots skipped (install gnuplot-nox)";
  if (r->csv_rows < 2) return "too few samples to plot for " + r->scenario.full_name();
  const Scenario& s = r->scenario;
  {  // PNGs of an earlier run into the same folder would be listed as this run's
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(r->out_dir, ec))
      if (e.path().extension() == ".png") fs::remove(e.path(), ec);
  }
  if (!WritePlotData(*r)) return "cannot write " + PlotDataPath(*r);
  const std::string csv = PlotDataPath(*r), dir = r->out_dir;
  const bool impedance = s.controller.mode == ControlMode::kImpedance;
  const bool step = s.trajectory.kind == TrajectoryKind::kStep;
  const std::string tag = " - " + s.full_name();
  const int n = r->njoints;
  std::vector<PlotSpec> plots;

  // Figs. 3 / 4: TCP position relative to the start, desired (dashed) and actual.
  {
    PlotSpec p;
    p.png = step ? "fig3_step_response.png" : "tcp_position.png";
    p.title = (step ? "Step response of the controller (cf. paper Fig. 3)" : "TCP position") + tag;
    p.ylabel = "TCP position - start [mm]";
    for (const char* ax : {"x", "y", "z"}) {
      p.series.push_back({csv, XY(std::string("p_rel_") + ax, 1000.0), std::string(ax) + " actual"});
      p.series.push_back({csv, XY(std::string("p_des_rel_") + ax, 1000.0), std::string(ax) + " desired",
                          "lines lw 1.2 dt 2"});
    }
    plots.push_back(p);
  }
  if (!step && s.trajectory.kind != TrajectoryKind::kHold) {
    PlotSpec p;
    p.png = "fig4_desired_trajectory.png";
    p.title = "Desired point-to-point trajectory (cf. paper Fig. 4)" + tag;
    p.ylabel = "desired TCP position - start [mm]";
    for (const char* ax : {"x", "y", "z"})
      p.series.push_back({csv, XY(std::string("p_des_rel_") + ax, 1000.0), std::string("x_d ") + ax});
    plots.push_back(p);
  }
  {
    PlotSpec p;
    p.png = step ? "translation_errors.png" : "fig5_translation_errors.png";
    p.title = (step ? std::string("Cartesian translation position errors")
                    : std::string("Cartesian translation position errors (cf. paper Fig. 5)")) + tag;
    p.ylabel = "p - p_d [mm]";
    for (const char* ax : {"x", "y", "z"})
      p.series.push_back({csv, XY(std::string("e_p_") + ax, 1000.0), std::string("e_") + ax});
    p.series.push_back({csv, XY("e_p_norm", 1000.0), "|e|", "lines lw 1.2 dt 3 lc rgb 'black'"});
    plots.push_back(p);
  }
  {
    PlotSpec p;
    p.png = "orientation_error.png";
    p.title = "TCP orientation error" + tag;
    p.ylabel = "rotation R R_d^T [deg]";
    for (const char* ax : {"x", "y", "z"})
      p.series.push_back({csv, XY(std::string("e_rot_") + ax, 180.0 / M_PI), std::string("about ") + ax});
    plots.push_back(p);
  }
  if (impedance) {
    PlotSpec p;
    p.png = "tank_energy.png";
    p.title = "Energy tank (32)-(35)" + tag;
    p.ylabel = "tank energy T [J]";
    std::ostringstream ex;
    ex << "set arrow from graph 0, first " << s.controller.tank.epsilon << " to graph 1, first "
       << s.controller.tank.epsilon << " nohead dt 2 lc rgb 'red'\n";
    p.extra = ex.str();
    p.series.push_back({csv, XY("tank_T"), "T (dashed red: epsilon)"});
    plots.push_back(p);
    PlotSpec q;
    q.png = "passivity_margin.png";
    q.title = "Passivity margin: int e_dot^T F_ext dt - (V1(t) - V1(0)), (39)" + tag;
    q.ylabel = "[J] (>= 0: passive)";
    q.series.push_back({csv, XY("passivity_margin"), "margin"});
    q.series.push_back({csv, XY("port_work"), "int e_dot^T F_ext dt", "lines lw 1.2 dt 2"});
    plots.push_back(q);
  }
  {
    PlotSpec p;
    p.png = "base_attitude.png";
    p.title = "Base (satellite) attitude change" + tag;
    p.ylabel = "rotation vector of R_B(t) R_B(0)^T [deg]";
    for (const char* ax : {"x", "y", "z"})
      p.series.push_back({csv, XY(std::string("base_rot_") + ax, 180.0 / M_PI), std::string("about ") + ax});
    plots.push_back(p);
  }
  {
    PlotSpec p;
    p.png = "joint_torques.png";
    p.title = "Link torques tau (torque sensors)" + tag;
    p.ylabel = "tau [Nm]";
    for (int i = 1; i <= n; ++i)
      p.series.push_back({csv, XY("tau_" + std::to_string(i)), "joint " + std::to_string(i)});
    plots.push_back(p);
    PlotSpec q;
    q.png = "motor_torques.png";
    q.title = "Motor torques u (link side)" + tag;
    q.ylabel = "u [Nm]";
    for (int i = 1; i <= n; ++i)
      q.series.push_back({csv, XY("u_" + std::to_string(i)), "joint " + std::to_string(i)});
    plots.push_back(q);
  }
  if (HasEnvironment(s)) {
    PlotSpec p;
    p.png = "contact_force.png";
    p.title = "External wrench at the TCP" + tag;
    p.ylabel = "F_ext [N]";
    for (const char* ax : {"fx", "fy", "fz"})
      p.series.push_back({csv, XY(std::string("F_ext_") + ax), ax});
    plots.push_back(p);
  }

  const std::string script = (fs::path(dir) / "plots.gp").string();
  {
    std::ofstream gp(script);
    if (!gp) return "cannot write " + script;
    gp << "set terminal " << Terminal() << "\n" << kHeader;
    for (const auto& p : plots) EmitPlot(gp, dir, p);
  }
  const std::string warn = RunGnuplot(script);
  for (const auto& p : plots) {
    const std::string path = (fs::path(dir) / p.png).string();
    if (fs::exists(path)) r->plots.push_back(path);
  }
  return warn;
}

std::vector<std::string> WriteComparisonPlots(const std::vector<const RunResult*>& variants,
                                              const std::string& dir, std::string* warning) {
  std::vector<std::string> out;
  if (variants.size() < 2 || !GnuplotAvailable()) return out;
  bool any_impedance = false, any_env = false;
  for (const auto* r : variants) {
    if (r->csv_rows < 2) return out;
    any_impedance |= r->scenario.controller.mode == ControlMode::kImpedance &&
                     r->scenario.controller.tank.enabled;
    any_env |= HasEnvironment(r->scenario);
  }
  const std::string name = variants.front()->scenario.name;
  std::vector<PlotSpec> plots;
  auto add = [&](const std::string& png, const std::string& title, const std::string& ylabel,
                 const std::string& col, double scale) {
    PlotSpec p;
    p.png = png;
    p.title = title + " - " + name;
    p.ylabel = ylabel;
    for (const auto* r : variants) {
      const std::string data = fs::exists(PlotDataPath(*r)) ? PlotDataPath(*r) : r->csv_path;
      p.series.push_back({data, XY(col, scale), r->scenario.variant});
    }
    plots.push_back(p);
  };
  add("compare_position_error.png", "TCP position error |p - p_d|, variants", "[mm]", "e_p_norm", 1000.0);
  add("compare_orientation_error.png", "TCP orientation error, variants", "[deg]", "e_rot_angle",
      180.0 / M_PI);
  add("compare_base_attitude.png", "Base attitude change, variants", "[deg]", "base_rot_angle",
      180.0 / M_PI);
  add("compare_passivity_margin.png", "Passivity margin, variants", "[J]", "passivity_margin", 1.0);
  if (any_impedance) add("compare_tank_energy.png", "Tank energy T, variants", "[J]", "tank_T", 1.0);
  if (any_env) add("compare_contact_force.png", "Contact force F_ext x, variants", "[N]", "F_ext_fx", 1.0);
  const std::string script = (fs::path(dir) / "compare.gp").string();
  {
    std::ofstream gp(script);
    if (!gp) return out;
    gp << "set terminal " << Terminal() << "\n" << kHeader;
    for (const auto& p : plots) EmitPlot(gp, dir, p);
  }
  const std::string w = RunGnuplot(script);
  if (!w.empty() && warning != nullptr) *warning = w;
  for (const auto& p : plots) {
    const std::string path = (fs::path(dir) / p.png).string();
    if (fs::exists(path)) out.push_back(path);
  }
  return out;
}

std::string MetricsLine(const RunResult& r) {
  const Metrics& m = r.metrics;
  std::ostringstream o;
  o << "max|e_p| " << Fmt(m.max_position_error, 1e3, 2) << " mm, rms " << Fmt(m.rms_position_error, 1e3, 2)
    << " mm, max|e_o| " << Fmt(m.max_orientation_error, 180.0 / M_PI, 3) << " deg";
  if (std::isfinite(m.overshoot))
    o << ", overshoot " << Fmt(m.overshoot, 100.0, 1) << " %, settling " << Fmt(m.settling_time, 1.0, 2) << " s";
  if (std::isfinite(m.min_tank_energy)) o << ", min T " << Fmt(m.min_tank_energy, 1.0, 3) << " J";
  if (std::isfinite(m.passivity_margin)) o << ", margin " << Fmt(m.passivity_margin, 1.0, 4) << " J";
  o << ", max|u| " << Fmt(m.max_motor_torque, 1.0, 1) << " Nm, base " << Fmt(m.base_attitude_drift, 180.0 / M_PI, 3)
    << " deg, " << Fmt(m.compute_time_mean, 1e6, 1) << " us/step";
  return o.str();
}

namespace {

struct Column {
  const char* header;
  std::string (*value)(const RunResult&);
};

const Column kColumns[] = {
    {"max pos. err [mm]", [](const RunResult& r) { return Fmt(r.metrics.max_position_error, 1e3, 2); }},
    {"RMS pos. err [mm]", [](const RunResult& r) { return Fmt(r.metrics.rms_position_error, 1e3, 2); }},
    {"max orient. err [deg]", [](const RunResult& r) { return Fmt(r.metrics.max_orientation_error, 180 / M_PI, 3); }},
    {"overshoot [%]", [](const RunResult& r) { return Fmt(r.metrics.overshoot, 100.0, 1); }},
    {"settling 2% [s]", [](const RunResult& r) { return Fmt(r.metrics.settling_time, 1.0, 2); }},
    {"min T [J]", [](const RunResult& r) { return Fmt(r.metrics.min_tank_energy, 1.0, 3); }},
    {"passivity margin [J]", [](const RunResult& r) { return Fmt(r.metrics.passivity_margin, 1.0, 4); }},
    {"max abs(u) [Nm]", [](const RunResult& r) { return Fmt(r.metrics.max_motor_torque, 1.0, 1); }},
    {"max abs(tau) [Nm]", [](const RunResult& r) { return Fmt(r.metrics.max_link_torque, 1.0, 1); }},
    {"max du/tick [Nm]", [](const RunResult& r) { return Fmt(r.metrics.max_torque_jump, 1.0, 3); }},
    {"base drift [deg]", [](const RunResult& r) { return Fmt(r.metrics.base_attitude_drift, 180 / M_PI, 3); }},
    {"max contact force [N]", [](const RunResult& r) { return Fmt(r.metrics.max_contact_force, 1.0, 1); }},
    {"ctrl time mean/max [us]", [](const RunResult& r) {
       return Fmt(r.metrics.compute_time_mean, 1e6, 1) + " / " + Fmt(r.metrics.compute_time_max, 1e6, 0);
     }},
};

std::string StatusText(const RunResult& r) {
  std::string s = r.passed() ? "PASS" : (r.status == RunStatus::kCompleted ? "FAIL" : ToString(r.status));
  return s;
}

std::string FailedChecks(const RunResult& r) {
  std::string o;
  for (const auto& c : r.checks) {
    if (c.pass) continue;
    o += (o.empty() ? "" : "; ") + c.metric + " = " + Fmt(c.value, 1.0, 6) + " (limit " + c.op + " " +
         Fmt(c.limit, 1.0, 6) + ")";
  }
  return o;
}

std::string HtmlEscape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else o += c;
  }
  return o;
}

/// What the paper reports for a scenario's figure (for the side-by-side in report.md).
std::string PaperStatement(const Scenario& s) {
  if (s.figure.find('3') != std::string::npos)
    return "Fig. 3: step response, 'the proposed controller can damp oscillations of the Cartesian "
           "position quite well' (D_xi = 0.7: a 2nd-order mode gives 4.6 % overshoot)";
  if (s.figure.find('4') != std::string::npos || s.figure.find('5') != std::string::npos)
    return "Figs. 4/5: point-to-point trajectory, 'position errors in the order of magnitude of 1cm'";
  return "";
}

}  // namespace

void WriteReport(std::vector<RunResult>& runs, const ReportInfo& info, std::vector<std::string>* warnings) {
  const std::string root = info.out_dir;
  // Comparison plots per scenario with several variants.
  std::map<std::string, std::vector<std::string>> compare;
  std::vector<std::string> order;
  {
    std::map<std::string, std::vector<const RunResult*>> groups;
    for (const auto& r : runs) {
      if (groups.find(r.scenario.name) == groups.end()) order.push_back(r.scenario.name);
      groups[r.scenario.name].push_back(&r);
    }
    for (const auto& name : order) {
      const auto& g = groups[name];
      if (g.size() < 2 || g.front()->out_dir.empty()) continue;
      std::string w;
      const std::string dir = fs::path(g.front()->out_dir).parent_path().string();
      compare[name] = WriteComparisonPlots(g, dir, &w);
      if (!w.empty() && warnings != nullptr) warnings->push_back(w);
    }
  }

  // summary.json
  {
    std::string cmd;
    for (char c : info.command) cmd += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
    std::string j = "{\n\"command\": \"" + cmd + "\",\n\"runs\": [\n";
    for (std::size_t i = 0; i < runs.size(); ++i) j += (i ? ",\n" : "") + SummaryJson(runs[i]);
    j += "]\n}\n";
    WriteFile((fs::path(root) / "summary.json").string(), j);
  }

  // report.md
  std::ostringstream md;
  int passed = 0;
  for (const auto& r : runs) passed += r.passed() ? 1 : 0;
  md << "# orbitank report\n\nProduced by `" << info.command << "` (" << runs.size() << " runs, " << passed
     << " passed, wall time " << Fmt(info.total_wall_time, 1.0, 1) << " s).\n\n";
  md << "Paper: Le Tien (2018), JCSC 34(1); Sec. 5 reports a step response (Fig. 3), a point-to-point "
        "trajectory (Fig. 4) and its translation errors (Fig. 5, ~1 cm). Metrics are defined in "
        "docs/scenarios.md (design D7); position errors are ground truth (plant TCP vs desired).\n\n";
  md << "| run | status |";
  for (const auto& c : kColumns) md << " " << c.header << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < std::size(kColumns); ++i) md << "---|";
  md << "\n";
  for (const auto& r : runs) {
    md << "| " << r.scenario.full_name() << " | " << StatusText(r) << " |";
    for (const auto& c : kColumns) md << " " << c.value(r) << " |";
    md << "\n";
  }
  md << "\n";
  for (const auto& name : order) {
    md << "## " << name << "\n\n";
    bool first = true;
    for (const auto& r : runs) {
      if (r.scenario.name != name) continue;
      if (first) {
        md << r.scenario.description << "\n\n";
        const std::string paper = PaperStatement(r.scenario);
        if (!paper.empty()) md << "**Paper:** " << paper << ".\n\n";
        first = false;
      }
      md << "### " << r.scenario.full_name() << ": " << StatusText(r) << "\n\n";
      md << "- metrics: " << MetricsLine(r) << "\n";
      if (!r.message.empty()) md << "- stopped early: " << r.message << " (the CSV is truncated there)\n";
      if (r.trajectory_stretch > 1.0 + 1e-9)
        md << "- trajectory stretched x" << Fmt(r.trajectory_stretch, 1.0, 2) << " to respect the velocity limits\n";
      for (const auto& c : r.checks)
        md << "- " << (c.pass ? "pass" : "**FAIL**") << ": " << c.metric << " = " << Fmt(c.value, 1.0, 6) << " "
           << c.op << " " << Fmt(c.limit, 1.0, 6) << "\n";
      md << "- files: `" << RelPath(r.csv_path, root) << "`, `" << RelPath(r.scenario_path, root) << "`\n\n";
      // The paper's figure next to ours.
      const std::string paper = PaperStatement(r.scenario);
      std::vector<std::string> figs;
      for (const auto& p : r.plots) {
        const std::string f = fs::path(p).filename().string();
        if (f.rfind("fig", 0) == 0) figs.push_back(p);
      }
      if (!paper.empty() && !figs.empty()) {
        md << "| paper | orbitank |\n|---|---|\n";
        for (const auto& f : figs) {
          const std::string fn = fs::path(f).filename().string();
          std::string which = fn.find("fig3") == 0   ? "Fig. 3: damped step, zeta = 0.7 design"
                              : fn.find("fig4") == 0 ? "Fig. 4: desired point-to-point trajectory"
                                                     : "Fig. 5: translation errors ~1 cm";
          md << "| " << which << " | ![](" << RelPath(f, root) << ") |\n";
        }
        md << "\n";
      }
      for (const auto& p : r.plots) {
        const std::string f = fs::path(p).filename().string();
        if (f.rfind("fig", 0) == 0 && !paper.empty()) continue;
        md << "![" << f << "](" << RelPath(p, root) << ")\n";
      }
      md << "\n";
    }
    if (compare.count(name)) {
      md << "### variants side by side\n\n";
      for (const auto& p : compare[name]) md << "![](" << RelPath(p, root) << ")\n";
      md << "\n";
    }
  }
  WriteFile((fs::path(root) / "report.md").string(), md.str());

  // index.html
  std::ostringstream h;
  h << "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>orbitank report</title>\n"
       "<style>body{font-family:sans-serif;margin:1.5em;max-width:1400px}table{border-collapse:collapse;"
       "font-size:90%}td,th{border:1px solid #bbb;padding:3px 6px;text-align:right}td:first-child{text-align:left}"
       ".pass{color:#070}.fail{color:#b00;font-weight:bold}img{width:620px;margin:4px;border:1px solid #ddd}"
       "</style></head><body>\n";
  h << "<h1>orbitank report</h1>\n<p>Produced by <code>" << HtmlEscape(info.command) << "</code>: "
    << runs.size() << " runs, " << passed << " passed. See also <a href=\"report.md\">report.md</a> and "
    << "<a href=\"summary.json\">summary.json</a>.</p>\n<table><tr><th>run</th><th>status</th>";
  for (const auto& c : kColumns) h << "<th>" << HtmlEscape(c.header) << "</th>";
  h << "</tr>\n";
  for (const auto& r : runs) {
    const std::string anchor = r.scenario.name + "_" + r.scenario.variant;
    h << "<tr><td><a href=\"#" << anchor << "\">" << HtmlEscape(r.scenario.full_name()) << "</a></td><td class=\""
      << (r.passed() ? "pass" : "fail") << "\">" << StatusText(r) << "</td>";
    for (const auto& c : kColumns) h << "<td>" << HtmlEscape(c.value(r)) << "</td>";
    h << "</tr>\n";
  }
  h << "</table>\n";
  for (const auto& name : order) {
    h << "<h2>" << HtmlEscape(name) << "</h2>\n";
    for (const auto& r : runs) {
      if (r.scenario.name != name) continue;
      const std::string anchor = r.scenario.name + "_" + r.scenario.variant;
      h << "<h3 id=\"" << anchor << "\">" << HtmlEscape(r.scenario.full_name()) << " - " << StatusText(r) << "</h3>\n";
      h << "<p>" << HtmlEscape(r.scenario.description) << "<br>" << HtmlEscape(MetricsLine(r));
      const std::string failed = FailedChecks(r);
      if (!failed.empty()) h << "<br><span class=\"fail\">failed: " << HtmlEscape(failed) << "</span>";
      if (!r.message.empty()) h << "<br><span class=\"fail\">" << HtmlEscape(r.message) << "</span>";
      h << "<br><a href=\"" << RelPath(r.csv_path, root) << "\">CSV</a> | <a href=\""
        << RelPath(r.summary_path, root) << "\">summary.json</a> | <a href=\"" << RelPath(r.scenario_path, root)
        << "\">scenario.yaml</a></p>\n";
      for (const auto& p : r.plots)
        h << "<a href=\"" << RelPath(p, root) << "\"><img src=\"" << RelPath(p, root) << "\" alt=\""
          << fs::path(p).filename().string() << "\"></a>\n";
    }
    if (compare.count(name)) {
      h << "<h3>" << HtmlEscape(name) << ": variants side by side</h3>\n";
      for (const auto& p : compare[name])
        h << "<a href=\"" << RelPath(p, root) << "\"><img src=\"" << RelPath(p, root) << "\"></a>\n";
    }
  }
  h << "</body></html>\n";
  WriteFile((fs::path(root) / "index.html").string(), h.str());
}

}  // namespace orbitank
