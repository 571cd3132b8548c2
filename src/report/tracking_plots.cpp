// The TCP against its reference: paper Figs. 3-5, the normalized step response and the
// orientation error.
#include <cmath>
#include <regex>
#include <sstream>

#include "orbitank/scenario/cascade_scenario.hpp"
#include "run_plot_sets.hpp"

namespace orbitank::report {
namespace {

const std::vector<std::string> kXyz = {"x", "y", "z"};

/// Unit step response of omega_n^2 / (s^2 + 2 zeta omega_n s + omega_n^2) at omega_n = 1.
double IdealStep(double zeta, double t) {
  if (t <= 0.0) return 0.0;
  if (zeta < 1.0) {
    const double wd = std::sqrt(1.0 - zeta * zeta);
    return 1.0 - std::exp(-zeta * t) * (std::cos(wd * t) + zeta / wd * std::sin(wd * t));
  }
  return 1.0 - std::exp(-t) * (1.0 + t);  // critically damped (zeta >= 1 drawn as 1)
}

/// 10 % -> 90 % rise time of IdealStep at omega_n = 1.
double IdealRiseTime(double zeta) {
  double t10 = -1.0;
  for (double t = 0.0; t < 50.0; t += 1e-4) {
    const double y = IdealStep(zeta, t);
    if (t10 < 0.0 && y >= 0.1) t10 = t;
    if (y >= 0.9) return t - t10;
  }
  return NAN;
}

/// The step along its direction, normalized to 0 -> 1, against the ideal second-order response
/// of the design damping ratio with omega_n matched to the measured rise time, and the 2 % band.
PlotSpec NormalizedStep(const RunResult& r, const std::string& csv) {
  const Scenario& s = r.scenario;
  const CascadeParams* c = CascadeOf(s);
  int axis = 0;  // the damping ratio of the axis the step mostly moves along
  s.trajectory.position.cwiseAbs().maxCoeff(&axis);
  const double zeta = c != nullptr ? std::min(1.0, c->impedance.gains.damping_ratio[axis]) : 1.0;
  const double wn = IdealRiseTime(zeta) / r.metrics.rise_time;
  PlotSpec p =
      Plot("step_normalized.png", "Normalized step against the ideal 2nd-order response" + Tag(s),
           "step along d: (p - p_0) . d / |d|^2");
  p.xlabel = "time after the step [s]";
  p.time_axis = false;  // shifted by the step's start: no time marks
  // d = the step of the logged reference (world frame, whatever trajectory.frame is).
  std::string dot;
  for (const std::string& ax : kXyz) {
    p.stats.push_back({csv, "p_des_rel_" + ax, "D" + ax, false});
    p.extra += "d" + ax + " = abs(D" + ax + "_max) > abs(D" + ax + "_min) ? D" + ax + "_max : D" +
               ax + "_min\n";
    dot += (dot.empty() ? "" : " + ") + Column("p_rel_" + ax) + "*d" + ax;
  }
  std::ostringstream x, e;
  x.precision(12);
  x << "(" << Column("t") << " - " << s.trajectory.start << ")";
  const std::string y = "(" + dot + ") / (dx*dx + dy*dy + dz*dz)";
  p.series.push_back({csv, x.str() + ":(" + y + ")", "measured"});
  if (std::isfinite(wn) && wn > 0.0) {
    e.precision(6);
    e << "zeta = " << zeta << ", omega_n = " << wn << " rad/s (from the rise time)";
    const double wd = std::sqrt(std::max(1e-12, 1.0 - zeta * zeta));
    std::ostringstream f;
    f.precision(17);
    f << "ideal(x) = x <= 0 ? 0 : 1 - exp(-" << zeta * wn << "*x) * (cos(" << wd * wn << "*x) + "
      << zeta / wd << "*sin(" << wd * wn << "*x))\n";
    p.extra += f.str();
    p.series.push_back({csv, x.str() + ":(ideal" + x.str() + ")", "ideal: " + e.str(),
                        "lines lw 1.2 dt 2 lc rgb 'black'"});
  }
  for (const char* band : {"0.98", "1.02"})
    p.series.push_back({csv, x.str() + ":(" + band + ")", std::string("2 % band (") + band + ")",
                        "lines lw 1 dt 3 lc rgb 'gray40'"});
  p.extra += "set xrange [-0.1:*]\nset key inside right bottom opaque box\n";
  return p;
}

}  // namespace

bool Reproduces(const Scenario& s, int number) {
  if (s.figure.find("Fig") == std::string::npos) return false;
  return std::regex_search(s.figure,
                           std::regex("(^|[^0-9])" + std::to_string(number) + "([^0-9]|$)"));
}

PlotSpec Plot(const std::string& png, const std::string& title, const std::string& ylabel) {
  PlotSpec p;
  p.png = png;
  p.title = title;
  p.ylabel = ylabel;
  return p;
}

std::string Tag(const Scenario& s) { return " - " + s.full_name(); }

std::vector<std::string> JointSuffixes(int n) {
  std::vector<std::string> out;
  for (int i = 1; i <= n; ++i) out.push_back(std::to_string(i));
  return out;
}

void AddTrackingPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots) {
  const Scenario& s = r.scenario;
  const bool step = s.trajectory.kind == TrajectoryKind::kStep;
  const bool fig3 = step && Reproduces(s, 3);
  PlotSpec pos = Plot(fig3   ? "fig3_step_response.png"
                      : step ? "step_response.png"
                             : "tcp_position.png",
                      (step ? std::string("Step response of the controller") : "TCP position") +
                          (fig3 ? " (cf. paper Fig. 3)" : "") + Tag(s),
                      "TCP position - start [mm]");
  for (const std::string& ax : kXyz) {  // desired dashed next to actual
    pos.series.push_back({csv, TimeSeries("p_rel_" + ax, kMm), ax + " actual"});
    pos.series.push_back(
        {csv, TimeSeries("p_des_rel_" + ax, kMm), ax + " desired", "lines lw 1.2 dt 2"});
  }
  plots->push_back(pos);
  if (step && s.trajectory.position.norm() > 0.0) plots->push_back(NormalizedStep(r, csv));
  // The desired path alone is the dashed half of tcp_position.png: drawn again only as Fig. 4.
  if (!step && s.trajectory.kind != TrajectoryKind::kHold && Reproduces(s, 4)) {
    PlotSpec des =
        Plot("fig4_desired_trajectory.png", "Desired TCP trajectory (cf. paper Fig. 4)" + Tag(s),
             "desired TCP position - start [mm]");
    AddSeries(&des, csv, "p_des_rel_", kXyz, kMm, "x_d ");
    plots->push_back(des);
  }
  const bool fig5 = !step && Reproduces(s, 5);
  PlotSpec err = Plot(fig5 ? "fig5_translation_errors.png" : "translation_errors.png",
                      std::string("Cartesian translation position errors") +
                          (fig5 ? " (cf. paper Fig. 5)" : "") + Tag(s),
                      "p - p_d [mm]");
  AddSeries(&err, csv, "e_p_", kXyz, kMm, "e_");
  err.series.push_back(
      {csv, TimeSeries("e_p_norm", kMm), "|e|", "lines lw 1.2 dt 3 lc rgb 'black'"});
  plots->push_back(err);
  PlotSpec rot =
      Plot("orientation_error.png", "TCP orientation error" + Tag(s), "rotation R R_d^T [deg]");
  AddSeries(&rot, csv, "e_rot_", kXyz, kDeg, "about ");
  plots->push_back(rot);
}

}  // namespace orbitank::report
