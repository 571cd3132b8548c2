// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The metrics a campaign records per run: those of summary.json without the timing ones (a
// rerun of the same seed differs only there), plus the verdict's worst-interval margins and the
// ticks spent in exceptional states (docs/campaigns.md#metrics).
#include <string>
#include <utility>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank {

using NamedValues = std::vector<std::pair<std::string, double>>;

/// Every campaign metric name, in the order of the run table.
const std::vector<std::string>& CampaignMetricNames();
bool IsCampaignMetric(const std::string& name);
/// Whether larger values are worse (errors, torques) or smaller ones (margins, tank energy).
bool HigherIsWorse(const std::string& name);

/// The campaign metrics of a run (names as CampaignMetricNames()).
NamedValues CampaignMetrics(const RunResult& r);

}  // namespace orbitank
