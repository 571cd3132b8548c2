// The free-floating base and the environment of one run: the satellite's attitude change and
// translation (the reaction to the arm and to contact forces), the momentum the free-floating
// system conserves, and the external wrench.
#include <initializer_list>
#include <utility>

#include "run_plot_sets.hpp"

namespace orbitank::report {
namespace {

const std::vector<std::string> kXyz = {"x", "y", "z"};

/// Linear and angular momentum of robot + target. At least +-0.01 on the axis: a conserved
/// momentum (numerically 1e-12) is drawn flat, not its rounding blown up to the full height.
PlotSpec Momentum(const Scenario& s, const std::string& csv) {
  const PlantOptions& o = s.plant.options;
  bool event_wrench = false;
  for (const EventConfig& e : s.events) event_wrench |= !e.wrench.empty();
  std::string causes;  // what acts on the system from outside
  for (const auto& [acts, what] : std::initializer_list<std::pair<bool, const char*>>{
           {!o.walls.empty(), "the walls"},
           {!o.wrenches.empty() || event_wrench, "scripted wrenches"},
           {o.base_attitude_control.enabled, "the base's attitude control"}})
    if (acts) causes += (causes.empty() ? "" : ", ") + std::string(what);
  PlotSpec p = Plot("momentum.png",
                    "Momentum of robot + target: " +
                        (causes.empty() ? std::string("constant (no external wrench)")
                                        : "changed only by " + causes) +
                        Tag(s),
                    "");
  PlotSpec linear = Plot("", "linear momentum", "[N s]");
  AddSeries(&linear, csv, "momentum_", kXyz, 1.0, "");
  PlotSpec angular = Plot("", "angular momentum about the world origin", "[N m s]");
  AddSeries(&angular, csv, "angular_momentum_", kXyz, 1.0, "");
  for (PlotSpec* panel : {&linear, &angular}) panel->extra = "set yrange [*<-0.01:0.01<*]\n";
  p.panels = {linear, angular};
  return p;
}

}  // namespace

bool HasEnvironment(const Scenario& s) {
  const PlantOptions& p = s.plant.options;
  return !p.walls.empty() || p.target.enabled || !p.wrenches.empty();
}

void AddBasePlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots) {
  const Scenario& s = r.scenario;
  PlotSpec att = Plot("base_attitude.png", "Base (satellite) attitude change" + Tag(s),
                      "rotation vector of R_B(t) R_B(0)^T [deg]");
  AddSeries(&att, csv, "base_rot_", kXyz, kDeg, "about ");
  plots->push_back(att);
  PlotSpec pos =
      Plot("base_translation.png", "Base (satellite) translation" + Tag(s), "p_B(t) - p_B(0) [mm]");
  for (const std::string& ax : kXyz) {
    pos.stats.push_back({csv, "base_p_" + ax, "B" + ax});
    std::string change = "(";  // appended: GCC 12 warns falsely on "(" + std::string&&
    change.append(Column("base_p_" + ax)).append(" - B" + ax + "_min)*1000");
    pos.series.push_back({csv, TimeExpr(change), ax});
  }
  plots->push_back(pos);
  if (s.model.base == BaseType::kFloating) plots->push_back(Momentum(s, csv));
  if (HasEnvironment(s)) {
    PlotSpec f = Plot("contact_force.png", "External wrench at the TCP" + Tag(s), "F_ext [N]");
    AddSeries(&f, csv, "F_ext_", {"fx", "fy", "fz"}, 1.0, "");
    f.series.push_back({csv, TimeExpr(ForceNorm()), "|F|", "lines lw 1.2 dt 3 lc rgb 'black'"});
    plots->push_back(f);
  }
}

std::string ForceNorm() {
  std::string sum;
  for (const char* c : {"F_ext_fx", "F_ext_fy", "F_ext_fz"})
    sum += (sum.empty() ? "" : " + ") + Column(c) + "**2";
  return "sqrt(" + sum + ")";
}

}  // namespace orbitank::report
