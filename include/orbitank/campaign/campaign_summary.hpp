// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The summary of a campaign from its run table: pass rate with a 95 % interval, what the runs
// demonstrate (success probability at 90 % and 95 % confidence), per-metric min / percentiles /
// max and the worst runs, the same per group (group_by) and the rates (e.g. of passivity
// violations). Computed from the rows alone, sorted by index, so one campaign, its resumption and
// its merged shards give the same summary, byte for byte (no timing in it: see timing.json).
#include <string>
#include <vector>

#include "orbitank/campaign/campaign_spec.hpp"
#include "orbitank/campaign/run_row.hpp"
#include "orbitank/campaign/statistics.hpp"

namespace orbitank {

struct MetricSummary {
  std::string name;
  long count = 0;  ///< runs with a finite value
  double min = 0, p05 = 0, p50 = 0, p95 = 0, p99 = 0, max = 0, mean = 0;
  std::vector<long> worst;  ///< indices of the worst runs (worst first), for worst metrics
};

struct RateSummary {
  std::string name;
  long hits = 0, runs = 0;
  Interval interval;    ///< 95 % Wilson
  double mean_hit = 0;  ///< mean metric value of the runs that hit (the size), NaN if none
};

struct GroupSummary {
  std::string label;  ///< "key=value, key=value"
  long runs = 0, passed = 0;
  Interval pass_interval;
  std::vector<RateSummary> rates;
  std::vector<MetricSummary> metrics;  ///< the worst metrics only
};

/// The spec's `require` judged on the counted runs.
struct RequirementSummary {
  bool active = false;
  double success = 0, confidence = 0;
  double lower_bound = 0;      ///< SuccessLowerBound(passed, runs, confidence)
  long zero_failure_runs = 0;  ///< runs without a failure that would demonstrate it
  bool met = false;
};

struct CampaignSummary {
  std::string name, hash;
  long planned = 0;  ///< runs of the spec (after an early stop: the stop point)
  long runs = 0, passed = 0, failed = 0, diverged = 0, errors = 0;
  Interval pass_interval;
  double success_90 = 0, success_95 = 0;  ///< lower bounds on the success probability
  bool complete = false;
  std::string stop_reason;  ///< why it stopped early ("" = it did not)
  std::vector<MetricSummary> metrics;
  std::vector<GroupSummary> groups;
  std::vector<RateSummary> rates;
  std::vector<long> kept;  ///< runs whose time series and replay were kept
  RequirementSummary requirement;
};

/// One line on the requirement ("" without one): met or not, the bound, the runs it takes.
std::string RequirementText(const RequirementSummary& r);

/// rows: sorted by index, only those that count (after an early stop: index < planned).
CampaignSummary Summarize(const CampaignSpec& spec, const std::vector<RunRow>& rows, long planned);

/// The runs to keep time series for: the worst `worst_count` of every worst metric, and (with
/// keep_series worst_and_failing) the first max_failing failed ones; sorted, unique.
std::vector<long> KeptRuns(const CampaignSpec& spec, const CampaignSummary& summary,
                           const std::vector<RunRow>& rows, std::size_t max_failing = 5);

std::string CampaignSummaryJson(const CampaignSummary& s);
std::string CampaignSummaryMarkdown(const CampaignSpec& spec, const CampaignSummary& s);

}  // namespace orbitank
