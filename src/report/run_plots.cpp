// The PNGs of one run (paper Figs. 3-5 and the energy, base and torque plots) and the overlays
// of a scenario's variants.
#include <cmath>
#include <filesystem>
#include <sstream>

#include "gnuplot.hpp"
#include "orbitank/report/plots.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"

namespace orbitank {

namespace fs = std::filesystem;
using report::AddSeries;
using report::PlotSpec;
using report::TimeSeries;

namespace {

const std::vector<std::string> kXyz = {"x", "y", "z"};
constexpr double kMm = 1000.0, kDeg = 180.0 / M_PI;

bool HasEnvironment(const Scenario& s) { return !s.contacts.empty() || !s.wrenches.empty(); }

bool Impedance(const Scenario& s) { return ImpedanceMode(s); }

PlotSpec Plot(const std::string& png, const std::string& title, const std::string& ylabel) {
  PlotSpec p;
  p.png = png;
  p.title = title;
  p.ylabel = ylabel;
  return p;
}

/// Figs. 3-5 and the orientation error: the TCP against its reference.
void AddTrackingPlots(const Scenario& s, const std::string& csv, std::vector<PlotSpec>* plots) {
  const bool step = s.trajectory.kind == TrajectoryKind::kStep;
  const std::string tag = " - " + s.full_name();
  PlotSpec pos =
      Plot(step ? "fig3_step_response.png" : "tcp_position.png",
           (step ? "Step response of the controller (cf. paper Fig. 3)" : "TCP position") + tag,
           "TCP position - start [mm]");
  for (const std::string& ax : kXyz) {  // desired dashed next to actual
    pos.series.push_back({csv, TimeSeries("p_rel_" + ax, kMm), ax + " actual"});
    pos.series.push_back(
        {csv, TimeSeries("p_des_rel_" + ax, kMm), ax + " desired", "lines lw 1.2 dt 2"});
  }
  plots->push_back(pos);
  if (!step && s.trajectory.kind != TrajectoryKind::kHold) {
    PlotSpec des = Plot("fig4_desired_trajectory.png",
                        "Desired point-to-point trajectory (cf. paper Fig. 4)" + tag,
                        "desired TCP position - start [mm]");
    AddSeries(&des, csv, "p_des_rel_", kXyz, kMm, "x_d ");
    plots->push_back(des);
  }
  PlotSpec err = Plot(step ? "translation_errors.png" : "fig5_translation_errors.png",
                      std::string("Cartesian translation position errors") +
                          (step ? "" : " (cf. paper Fig. 5)") + tag,
                      "p - p_d [mm]");
  AddSeries(&err, csv, "e_p_", kXyz, kMm, "e_");
  err.series.push_back(
      {csv, TimeSeries("e_p_norm", kMm), "|e|", "lines lw 1.2 dt 3 lc rgb 'black'"});
  plots->push_back(err);
  PlotSpec rot =
      Plot("orientation_error.png", "TCP orientation error" + tag, "rotation R R_d^T [deg]");
  AddSeries(&rot, csv, "e_rot_", kXyz, kDeg, "about ");
  plots->push_back(rot);
}

/// The tank (32)-(35) and the cumulative generated energy (the balance (39)).
void AddEnergyPlots(const Scenario& s, const std::string& csv, std::vector<PlotSpec>* plots) {
  const std::string tag = " - " + s.full_name();
  PlotSpec tank = Plot("tank_energy.png", "Energy tank (32)-(35)" + tag, "tank energy T [J]");
  std::ostringstream line;
  const double epsilon = CascadeOf(s)->impedance.tank.epsilon;
  line << "set arrow from graph 0, first " << epsilon << " to graph 1, first " << epsilon
       << " nohead dt 2 lc rgb 'red'\n";
  tank.extra = line.str();
  tank.series.push_back({csv, TimeSeries("tank_T"), "T (dashed red: epsilon)"});
  plots->push_back(tank);
  // -m(t): energy the loop generated since t = 0, net of what it dissipated; its largest rise
  // is the worst-interval margin (docs/controllers.md, "Passivity margins of a run").
  PlotSpec gen =
      Plot("generated_energy.png", "Cumulative generated energy -(W(0,t) - (S(t) - S(0)))" + tag,
           "[J] (a rise: energy generated)");
  gen.series.push_back({csv, TimeSeries("passivity_margin", -1.0), "against V1 (controller)"});
  gen.series.push_back({csv, TimeSeries("true_energy_margin", -1.0), "against the true energy",
                        "lines lw 1.2 dt 2"});
  plots->push_back(gen);
}

/// Base attitude, joint and motor torques, and the external wrench.
void AddPlantPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots) {
  const Scenario& s = r.scenario;
  const std::string tag = " - " + s.full_name();
  PlotSpec base = Plot("base_attitude.png", "Base (satellite) attitude change" + tag,
                       "rotation vector of R_B(t) R_B(0)^T [deg]");
  AddSeries(&base, csv, "base_rot_", kXyz, kDeg, "about ");
  plots->push_back(base);
  std::vector<std::string> joints;
  for (int i = 1; i <= r.njoints; ++i) joints.push_back(std::to_string(i));
  PlotSpec tau = Plot("joint_torques.png", "Link torques tau (torque sensors)" + tag, "tau [Nm]");
  AddSeries(&tau, csv, "tau_", joints, 1.0, "joint ");
  plots->push_back(tau);
  PlotSpec u = Plot("motor_torques.png", "Motor torques u (link side)" + tag, "u [Nm]");
  AddSeries(&u, csv, "u_", joints, 1.0, "joint ");
  plots->push_back(u);
  if (HasEnvironment(s)) {
    PlotSpec f = Plot("contact_force.png", "External wrench at the TCP" + tag, "F_ext [N]");
    AddSeries(&f, csv, "F_ext_", {"fx", "fy", "fz"}, 1.0, "");
    plots->push_back(f);
  }
}

}  // namespace

std::string WriteRunPlots(RunResult* r) {
  r->plots.clear();
  if (r->out_dir.empty() || r->csv_path.empty() || !r->scenario.output.plots) return "";
  if (!GnuplotAvailable()) return "gnuplot not found: plots skipped (install gnuplot-nox)";
  if (r->csv_rows < 2) return "too few samples to plot for " + r->scenario.full_name();
  {  // PNGs of an earlier run into the same folder would be listed as this run's
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(r->out_dir, ec))
      if (e.path().extension() == ".png") fs::remove(e.path(), ec);
  }
  if (!report::WritePlotData(*r)) return "cannot write " + report::PlotDataPath(*r);
  const std::string csv = report::PlotDataPath(*r);
  std::vector<PlotSpec> plots;
  AddTrackingPlots(r->scenario, csv, &plots);
  if (Impedance(r->scenario)) AddEnergyPlots(r->scenario, csv, &plots);
  AddPlantPlots(*r, csv, &plots);
  return report::RenderPlots(r->out_dir, "plots.gp", plots, &r->plots);
}

std::vector<std::string> WriteComparisonPlots(const std::vector<const RunResult*>& variants,
                                              const std::string& dir, std::string* warning) {
  std::vector<std::string> out;
  if (variants.size() < 2 || !GnuplotAvailable()) return out;
  bool any_tank = false, any_env = false;
  for (const auto* r : variants) {
    if (r->csv_rows < 2) return out;
    any_tank |= ActiveTank(r->scenario) != nullptr;
    any_env |= HasEnvironment(r->scenario);
  }
  const std::string name = variants.front()->scenario.name;
  std::vector<PlotSpec> plots;
  auto add = [&](const std::string& png, const std::string& title, const std::string& ylabel,
                 const std::string& col, double scale) {
    PlotSpec p = Plot(png, title + " - " + name, ylabel);
    for (const auto* r : variants) {
      const std::string data =
          fs::exists(report::PlotDataPath(*r)) ? report::PlotDataPath(*r) : r->csv_path;
      p.series.push_back({data, TimeSeries(col, scale), r->scenario.variant});
    }
    plots.push_back(p);
  };
  add("compare_position_error.png", "TCP position error |p - p_d|, variants", "[mm]", "e_p_norm",
      kMm);
  add("compare_orientation_error.png", "TCP orientation error, variants", "[deg]", "e_rot_angle",
      kDeg);
  add("compare_base_attitude.png", "Base attitude change, variants", "[deg]", "base_rot_angle",
      kDeg);
  add("compare_generated_energy.png", "Cumulative generated energy against V1, variants",
      "[J] (a rise: energy generated)", "passivity_margin", -1.0);
  if (any_tank) add("compare_tank_energy.png", "Tank energy T, variants", "[J]", "tank_T", 1.0);
  if (any_env)
    add("compare_contact_force.png", "Contact force F_ext x, variants", "[N]", "F_ext_fx", 1.0);
  const std::string w = report::RenderPlots(dir, "compare.gp", plots, &out);
  if (!w.empty() && warning != nullptr) *warning = w;
  return out;
}

}  // namespace orbitank
