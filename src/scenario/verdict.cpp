#include "orbitank/scenario/verdict.hpp"

#include <cmath>

#include "orbitank/scenario/cascade_scenario.hpp"

namespace orbitank {

namespace {

bool PortWithinBudget(const PassivityMargins& p, const NamedPortBudget& port) {
  const double g = p.*port.generation;
  return std::isnan(g) || g <= port.budget;
}

}  // namespace

double JudgedTrueEnergyMargin(const PassivityMargins& p) {
  for (const NamedPortBudget& port : kNamedPortBudgets)
    if (!PortWithinBudget(p, port)) return p.true_energy;
  return p.true_energy_explained;
}

void AppendVerdictChecks(const Scenario& s, const PassivityMargins& p, const StatusCounts& c,
                         const Metrics& m, std::vector<Check>* checks) {
  const ThresholdConfig& th = s.thresholds;
  const bool unstable = th.expect_unstable;  // an instability passes limits and drains the tank
  auto at_most = [&](const char* name, double v, double lim) {
    checks->push_back({name, "<=", v, lim, !std::isnan(v) && v <= lim});
  };
  auto at_least = [&](const char* name, double v, double lim) {
    checks->push_back({name, ">=", v, lim, !std::isnan(v) && v >= lim});
  };
  at_most("non_finite_ticks", static_cast<double>(c.non_finite), 0.0);
  if (!th.allow_joint_limit && !unstable)
    at_most("joint_limit_ticks", static_cast<double>(c.joint_limit), 0.0);
  const EnergyTankParams* tank = ActiveTank(s);
  if (tank && !th.allow_tank_deficit && !unstable)
    at_most("tank_deficit_ticks", static_cast<double>(c.tank_deficit), 0.0);
  if (tank && !th.allow_tank_below_epsilon && !unstable)
    at_least("tank_above_epsilon", m.min_tank_energy, tank->epsilon - kTankEpsilonTolerance);
  if (th.min_interval_margin)
    at_least("interval_passivity_margin", p.ctrl_interval, *th.min_interval_margin);
  // The tank's promise, judged against physics (passivity_margin.hpp): the true book with the
  // named ports (torque loop, base reaction, null space: each generates outside every storage
  // and is reported), by default for every run with a tank; a run that demonstrates an
  // instability is judged by its evidence instead.
  // Each port's credit is bounded: beyond its budget a port explains nothing, the margin is
  // the true book's alone, and if that misses the limit the port fails the run by its name.
  const double margin = JudgedTrueEnergyMargin(p);
  if (th.min_true_energy_margin || (tank && !unstable)) {
    const double limit = th.min_true_energy_margin.value_or(kTrueEnergyMarginTarget);
    at_least("true_energy_with_ports", margin, limit);
    const bool missed = !checks->back().pass;
    for (const NamedPortBudget& port : kNamedPortBudgets)
      if (missed && !PortWithinBudget(p, port))
        at_most(port.check, p.*port.generation, port.budget);
  }
  // A counterexample (e.g. no tank) shows its generation beyond the named ports: the margin must
  // reach below the limit.
  if (th.max_true_energy_margin)
    at_most("true_energy_violation", margin, *th.max_true_energy_margin);
  if (th.max_singular_ticks)
    at_most("singular_ticks", static_cast<double>(c.singular), *th.max_singular_ticks);
}

void AppendEventChecks(const ThresholdConfig& th, const std::vector<EventOutcome>& events,
                       std::vector<Check>* checks) {
  bool all_applied = true;
  for (const EventOutcome& e : events) all_applied = all_applied && e.applied;
  auto at_most = [&](const char* name, const std::optional<double>& lim,
                     double EventOutcome::*field) {
    if (!lim) return;
    const double v = all_applied ? MaxOverEvents(events, field) : EventOutcome::kNaN;
    checks->push_back({name, "<=", v, *lim, !std::isnan(v) && v <= *lim});
  };
  at_most("max_event_torque_jump", th.max_event_torque_jump, &EventOutcome::torque_jump);
  at_most("max_event_tcp_jump", th.max_event_tcp_jump, &EventOutcome::tcp_jump);
}

}  // namespace orbitank
