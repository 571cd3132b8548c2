#include "orbitank/campaign/campaign_metrics.hpp"

#include <algorithm>

#include "orbitank/scenario/verdict.hpp"

namespace orbitank {

namespace {

bool IsTiming(const std::string& name) { return name.starts_with("compute_time"); }

}  // namespace

const std::vector<std::string>& CampaignMetricNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> out;
    for (const auto& m : MetricValues(Metrics{}))
      if (!IsTiming(m.name)) out.emplace_back(m.name);
    for (const char* extra : {"interval_margin", "true_energy_margin", "true_energy_with_ports"})
      out.emplace_back(extra);
    for (const NamedPortBudget& port : kNamedPortBudgets) out.emplace_back(port.check);
    for (const char* extra :
         {"tank_deficit_ticks", "tank_empty_ticks", "saturated_ticks", "joint_limit_ticks"})
      out.emplace_back(extra);
    return out;
  }();
  return names;
}

bool IsCampaignMetric(const std::string& name) {
  const auto& n = CampaignMetricNames();
  return std::find(n.begin(), n.end(), name) != n.end();
}

bool HigherIsWorse(const std::string& name) {
  // Margins and energies left in the tank are worse when small; a short simulated time means
  // the run stopped early.
  return !(name.ends_with("_margin") || name == "true_energy_with_ports" ||
           name.ends_with("tank_energy") || name == "simulated_time");
}

NamedValues CampaignMetrics(const RunResult& r) {
  NamedValues out;
  for (const auto& m : MetricValues(r.metrics))
    if (!IsTiming(m.name)) out.emplace_back(m.name, m.value);
  const StatusCounts& c = r.status_counts;
  out.emplace_back("interval_margin", r.passivity.ctrl_interval);
  out.emplace_back("true_energy_margin", r.passivity.true_energy);
  // The verdict's own margin and port generations (verdict.hpp), as `orbitank run` judges them.
  out.emplace_back("true_energy_with_ports", JudgedTrueEnergyMargin(r.passivity));
  for (const NamedPortBudget& port : kNamedPortBudgets)
    out.emplace_back(port.check, r.passivity.*port.generation);
  out.emplace_back("tank_deficit_ticks", static_cast<double>(c.tank_deficit));
  out.emplace_back("tank_empty_ticks", static_cast<double>(c.tank_empty));
  out.emplace_back("saturated_ticks", static_cast<double>(c.saturated));
  out.emplace_back("joint_limit_ticks", static_cast<double>(c.joint_limit));
  return out;
}

}  // namespace orbitank
