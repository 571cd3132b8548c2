#include "orbitank/scenario/verdict.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

namespace orbitank {

namespace {

std::string Num(double v) {
  if (!std::isfinite(v)) return "null";
  char buf[40];
  std::snprintf(buf, sizeof(buf), "%.9g", v);
  return buf;
}

}  // namespace

void AppendVerdictChecks(const Scenario& s, const PassivityMargins& p, const StatusCounts& c,
                         const Metrics& m, std::vector<Check>* checks) {
  const ThresholdConfig& th = s.thresholds;
  auto at_most = [&](const char* name, double v, double lim) {
    checks->push_back({name, "<=", v, lim, !std::isnan(v) && v <= lim});
  };
  auto at_least = [&](const char* name, double v, double lim) {
    checks->push_back({name, ">=", v, lim, !std::isnan(v) && v >= lim});
  };
  at_most("non_finite_ticks", static_cast<double>(c.non_finite), 0.0);
  if (!th.allow_joint_limit) at_most("joint_limit_ticks", static_cast<double>(c.joint_limit), 0.0);
  const bool tank = s.controller.mode == ControlMode::kImpedance && s.controller.tank.enabled;
  if (tank && !th.allow_tank_deficit)
    at_most("tank_deficit_ticks", static_cast<double>(c.tank_deficit), 0.0);
  if (tank && !th.allow_tank_below_epsilon)
    at_least("tank_above_epsilon", m.min_tank_energy,
             s.controller.tank.epsilon - kTankEpsilonTolerance);
  if (th.min_interval_margin)
    at_least("interval_passivity_margin", p.ctrl_interval, *th.min_interval_margin);
  if (th.min_true_energy_margin)
    at_least("true_energy_margin", p.true_energy, *th.min_true_energy_margin);
}

std::string VerdictJson(const PassivityMargins& p, const StatusCounts& c) {
  std::ostringstream o;
  o << "  \"passivity\": {\n"
    << "    \"interval_margin\": " << Num(p.ctrl_interval) << ",\n"
    << "    \"interval_margin_from\": " << Num(p.ctrl_interval_t1) << ",\n"
    << "    \"interval_margin_to\": " << Num(p.ctrl_interval_t2) << ",\n"
    << "    \"interval_margin_torque_loop_port\": " << Num(p.ctrl_interval_loop) << ",\n"
    << "    \"torque_loop_work\": " << Num(p.torque_loop_work) << ",\n"
    << "    \"true_energy_margin\": " << Num(p.true_energy) << ",\n"
    << "    \"true_energy_margin_from\": " << Num(p.true_energy_t1) << ",\n"
    << "    \"true_energy_margin_to\": " << Num(p.true_energy_t2) << ",\n"
    << "    \"true_energy_margin_explained\": " << Num(p.true_energy_explained) << ",\n"
    << "    \"drive_port_work\": " << Num(p.drive_port_work) << ",\n"
    << "    \"base_reaction_work\": " << Num(p.base_reaction_work) << ",\n"
    << "    \"reference_work\": " << Num(p.reference_work) << ",\n"
    << "    \"energy_balance_residual\": " << Num(p.energy_balance_residual) << "\n"
    << "  },\n";
  o << "  \"status_counts\": {\"ticks\": " << c.ticks << ", \"saturated\": " << c.saturated
    << ", \"singular\": " << c.singular << ", \"bad_input_hold\": " << c.bad_input
    << ", \"tank_empty\": " << c.tank_empty << ", \"tank_deficit\": " << c.tank_deficit
    << ", \"joint_limit\": " << c.joint_limit << ", \"non_finite\": " << c.non_finite
    << ", \"worst_joint\": " << c.worst_joint
    << ", \"worst_joint_excess\": " << Num(c.worst_joint_excess) << "},\n";
  return o.str();
}

}  // namespace orbitank
