// Joint-level plots of one run: the torque loop (tau against tau_d per joint, around the step of a
// step response), motor torques, link deflection theta - q, the friction observer against the
// plant's friction, and the joint motion.
#include <sstream>

#include "orbitank/scenario/cascade_scenario.hpp"
#include "run_plot_sets.hpp"

namespace orbitank::report {
namespace {

/// One panel per joint with the given curves (column prefix, title, style).
PlotSpec PerJoint(const std::string& png, const std::string& title, const std::string& ylabel,
                  int n, const std::string& csv,
                  const std::vector<std::vector<std::string>>& curves, const std::string& extra) {
  PlotSpec p = Plot(png, title, "");
  for (const std::string& j : JointSuffixes(n)) {
    PlotSpec panel = Plot("", "joint " + j, ylabel);
    for (const auto& c : curves) panel.series.push_back({csv, TimeSeries(c[0] + j), c[1], c[2]});
    panel.extra = extra;
    p.panels.push_back(panel);
  }
  return p;
}

/// The time window of the step (or "" for the whole run).
std::string StepWindow(const Scenario& s) {
  if (s.trajectory.kind != TrajectoryKind::kStep) return "";
  std::ostringstream o;
  o << "set xrange [" << std::max(0.0, s.trajectory.start - 0.1) << ":"
    << std::min(s.duration, s.trajectory.start + 1.0) << "]\n";
  return o.str();
}

/// A curve per joint of expression(j) (e.g. a difference of two columns).
PlotSpec Joints(const std::string& png, const std::string& title, const std::string& ylabel,
                int n, const std::string& csv, std::string (*expression)(const std::string&)) {
  PlotSpec p = Plot(png, title, ylabel);
  for (const std::string& j : JointSuffixes(n))
    p.series.push_back({csv, TimeExpr(expression(j)), "joint " + j});
  return p;
}

// (Expressions built by appending: GCC 12 warns falsely on "literal" + std::string&&.)
std::string Deflection(const std::string& j) {
  std::string e = "(";
  return e.append(Column("theta_" + j)).append(" - ").append(Column("q_" + j)).append(")*1000");
}

std::string Motion(const std::string& j) {
  std::string e = "(";
  return e.append(Column("q_" + j)).append(" - Q" + j + "_min)*").append(std::to_string(kDeg));
}

}  // namespace

void AddJointPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots) {
  const Scenario& s = r.scenario;
  const int n = r.njoints;
  const CascadeParams* cascade = CascadeOf(s);
  const char* dashed = "lines lw 1.2 dt 2";
  if (cascade != nullptr) {
    plots->push_back(PerJoint(
        "joint_torques.png",
        "Torque loop (11): link torque tau (sensor) and desired tau_d" +
            std::string(StepWindow(s).empty() ? "" : ", around the step") + Tag(s),
        "[Nm]", n, csv, {{"tau_", "tau", "lines lw 1.5"}, {"tau_d_", "tau_d", dashed}},
        StepWindow(s)));
  } else {
    PlotSpec tau = Plot("joint_torques.png", "Link torques tau (torque sensors)" + Tag(s), "[Nm]");
    AddSeries(&tau, csv, "tau_", JointSuffixes(n), 1.0, "joint ");
    plots->push_back(tau);
  }
  PlotSpec u = Plot("motor_torques.png", "Motor torques u (link side)" + Tag(s), "u [Nm]");
  AddSeries(&u, csv, "u_", JointSuffixes(n), 1.0, "joint ");
  plots->push_back(u);
  plots->push_back(Joints("link_deflection.png", "Elastic joints: deflection theta - q (3)" + Tag(s),
                          "theta - q [mrad]", n, csv, Deflection));
  if (cascade != nullptr && cascade->friction.enabled)
    plots->push_back(PerJoint("friction.png",
                              "Friction observer estimate against the plant's friction" + Tag(s),
                              "[Nm]", n, csv,
                              {{"tau_f_", "true friction", "lines lw 1.5"},
                               {"tau_f_hat_", "observer estimate", dashed}},
                              ""));
  PlotSpec motion = Joints("joint_motion.png",
                           "Joint motion q - q(0) (null-space motion where the TCP holds still)" +
                               Tag(s),
                           "q - q(0) [deg]", n, csv, Motion);
  for (const std::string& j : JointSuffixes(n)) motion.stats.push_back({csv, "q_" + j, "Q" + j});
  plots->push_back(motion);
}

}  // namespace orbitank::report
