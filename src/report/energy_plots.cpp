// Energy plots of one run: the tank (32)-(35) with its flows and valves, the cumulative
// generated energy (the balance (39)), the stiffness K_c(q) the tank pays for, and the plant's own
// energy balance.
#include <sstream>

#include "orbitank/scenario/cascade_scenario.hpp"
#include "run_plot_sets.hpp"

namespace orbitank::report {
namespace {

const char* kDashed = "lines lw 1.2 dt 2";

/// T from zero up (a small change is not blown up to the full height) with epsilon in range.
PlotSpec TankEnergy(const Scenario& s, const EnergyTankParams& tank, const std::string& csv) {
  PlotSpec p = Plot("tank_energy.png", "Energy tank T (32)-(35)" + Tag(s), "tank energy T [J]");
  std::ostringstream eps;
  eps.precision(10);
  eps << tank.epsilon;
  p.series.push_back({csv, TimeSeries("tank_T"), "T"});
  p.series.push_back({csv, TimeExpr(eps.str()), "epsilon = " + eps.str() + " J (35)",
                      "lines lw 1.2 dt 2 lc rgb 'red'"});
  p.extra = "set yrange [0:*]\n";
  return p;
}

PlotSpec TankFlows(const Scenario& s, const std::string& csv) {
  PlotSpec p = Plot("tank_flows.png", "Energy tank: flows, valves, deficit" + Tag(s), "");
  PlotSpec power = Plot("", "power in and out", "[W]");
  AddCurves(&power, csv,
            {{"tank_inflow", "in: sigma delta P_diss"}, {"tank_outflow", "out: P_out", kDashed}});
  PlotSpec valves = Plot("", "valves", "[-]");
  AddCurves(&valves, csv,
            {{"tank_gamma", "gamma (outflow)"}, {"tank_sigma", "sigma (inflow)", kDashed}});
  // Room above 1 for the key: an open valve (1) would run under it.
  valves.extra = "set yrange [-0.05:1.45]\n";
  PlotSpec energy = Plot("", "energy in and out, deficit", "[J]");
  AddCurves(&energy, csv,
            {{"tank_E_in", "int in"},
             {"tank_E_out", "int out", kDashed},
             {"tank_deficit", "deficit (0: passive)"}});
  p.panels = {power, valves, energy};
  return p;
}

/// -m(t): the energy the loop generated since t = 0, net of what it dissipated, against the
/// controller's storage and against the true energy; its largest rise is the worst-interval
/// margin (docs/controllers.md, "Passivity margins of a run").
PlotSpec GeneratedEnergy(const Scenario& s, bool tank, const std::string& csv) {
  PlotSpec p =
      Plot("generated_energy.png", "Cumulative generated energy -(W(0,t) - (S(t) - S(0)))" + Tag(s),
           "[J] (a rise: energy generated)");
  p.series.push_back({csv, TimeSeries("passivity_margin", -1.0),
                      tank ? "against V1 (38), with the tank" : "against (31), no tank"});
  p.series.push_back(
      {csv, TimeSeries("true_energy_margin", -1.0), "against the true energy", kDashed});
  return p;
}

/// K_c(q) (7): the principal values of its translation and rotation blocks (the stiffness
/// ellipsoids' axes) and, of the whole 6x6 matrix, the extreme eigenvalues and the smallest of
/// K_c - K_c_const (>= 0: K_c_const below K_c, so an empty tank makes the robot softer).
PlotSpec Stiffness(const Scenario& s, const std::string& csv) {
  PlotSpec p = Plot("stiffness_eigenvalues.png", "Cartesian stiffness K_c(q) (7)" + Tag(s), "");
  PlotSpec trans = Plot("", "translation block: principal stiffnesses", "[N/m]");
  AddSeries(&trans, csv, "Kc_trans_", {"1", "2", "3"}, 1.0, "k_");
  PlotSpec rot = Plot("", "rotation block: principal stiffnesses", "[Nm/rad]");
  AddSeries(&rot, csv, "Kc_rot_", {"1", "2", "3"}, 1.0, "k_");
  PlotSpec whole = Plot("", "6x6 K_c: eigenvalues", "[N/m, Nm/rad]");
  AddCurves(&whole, csv,
            {{"Kc_eig_max", "max eig K_c"},
             {"Kc_eig_min", "min eig K_c"},
             {"Kc_minus_Kconst_min_eig", "min eig (K_c - K_c_const): >= 0, K_c_const below K_c",
              kDashed}});
  whole.extra = "set key inside right center opaque\n";  // between max and min
  p.panels = {trans, rot, whole};
  return p;
}

PlotSpec EnergyBalance(const Scenario& s, const std::string& csv) {
  PlotSpec p = Plot("energy_balance.png", "Plant energy balance" + Tag(s), "");
  PlotSpec terms = Plot("", "energy and the work on the plant", "[J]");
  AddCurves(&terms, csv,
            {{"E_plant", "E stored (kinetic + potential)"},
             {"E_actuator_work", "actuator work", kDashed},
             {"E_friction", "friction dissipation", kDashed},
             {"E_external_work", "external work", kDashed}});
  // The works are cumulative: they end high on the right, where the panels' key would hide them.
  terms.extra = "set key inside left top opaque\n";
  PlotSpec residual = Plot("", "residual (integration error)", "[J]");
  AddCurves(&residual, csv, {{"E_balance_residual", "(E - E(0)) - net input"}});
  p.panels = {terms, residual};
  return p;
}

}  // namespace

void AddEnergyPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots) {
  const Scenario& s = r.scenario;
  const EnergyTankParams* tank = ActiveTank(s);
  if (ImpedanceMode(s)) {
    if (tank != nullptr) {
      plots->push_back(TankEnergy(s, *tank, csv));
      plots->push_back(TankFlows(s, csv));
    }
    plots->push_back(GeneratedEnergy(s, tank != nullptr, csv));
    plots->push_back(Stiffness(s, csv));
  }
  plots->push_back(EnergyBalance(s, csv));
}

}  // namespace orbitank::report
