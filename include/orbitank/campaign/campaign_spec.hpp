// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A campaign: one base scenario run many times with sampled or swept values of any scenario key
// (docs/campaigns.md). A spec file (YAML):
//
//   name: robustness_mc
//   base: point_to_point          # built-in scenario or file (relative to the spec)
//   variant: impedance            # the base's variant (or sample the key `variant`)
//   set: {duration: 7.0}          # fixed overrides of every run (the `--set key=value` keys)
//   runs: 230                     # Monte Carlo samples (per grid point)
//   seed: 2026
//   parameters:                   # key -> distribution
//     plant.perturbation.link_mass_scale: {uniform: [0.8, 1.2]}
//     plant.sensors.tau.noise_stddev: {normal: {mean: 0.05, stddev: 0.02, min: 0.0}}
//     controller.tank.epsilon: {log_uniform: [0.01, 1.0]}
//     plant.sensors.delay_ticks: {integer: [0, 2]}
//     variant: {choice: [impedance, position]}
//   grid:                         # full-factorial sweep: key -> values
//     controller.stiffness_mode: [nominal, constant]
//   group_by: [variant]           # pass rate and statistics per value of these keys
//   worst: {count: 3, metrics: [max_position_error, interval_margin]}
//   keep_series: worst_and_failing   # none | worst | worst_and_failing
//   stop: {pass_rate_halfwidth: 0.03, min_runs: 100, every: 50}
//   rates: [{name: violation, metric: interval_margin, below: -0.001}]
//   require: {success: 0.99, confidence: 0.9}   # exit code 2 unless demonstrated
//
// A varied name starting with `$` is a variable, not a key: its value replaces `${name}` in the
// `set` values (to vary a value inside a list, e.g. one wrench: `wrenches: "[{..., wrench: [0,
// ${load}, 0, 0, 0, 0]}]"`). Unknown keys, wrong types and impossible values throw ConfigError
// "<file>:<line>: <key>: ...".
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace orbitank {

enum class DistributionKind { kUniform, kNormal, kLogUniform, kInteger, kChoice };

/// How one scenario key is drawn.
struct ParameterSpec {
  std::string key;  ///< scenario key path ("plant.perturbation.link_mass_scale") or "variant"
  DistributionKind kind = DistributionKind::kUniform;
  double min = 0.0, max = 0.0;      ///< uniform, log-uniform, integer (inclusive); normal bounds
  double mean = 0.0, stddev = 0.0;  ///< normal
  std::vector<std::string> values;  ///< choice: YAML values as text
};

/// One axis of a full-factorial grid.
struct GridAxis {
  std::string key;
  std::vector<std::string> values;  ///< YAML values as text
};

/// Early stop: once the 95 % interval on the pass rate (or on a metric percentile) is narrow
/// enough. Checked on the first n runs for n = min_runs, min_runs + every, ... so the stop point
/// does not depend on the scheduling.
struct StopRule {
  double pass_rate_halfwidth = 0.0;  ///< 0 = not used
  std::string metric;                ///< "" = not used
  double percentile = 0.95;          ///< of metric, in (0, 1)
  double metric_halfwidth = 0.0;     ///< half-width of the interval on that percentile
  long min_runs = 0;
  long every = 0;
  bool active() const { return pass_rate_halfwidth > 0.0 || !metric.empty(); }
};

/// The share of runs whose metric crosses a level (e.g. passivity violations), per group.
struct RateSpec {
  std::string name, metric;
  std::optional<double> below, above;
};

/// What the campaign must demonstrate for exit code 0: the one-sided lower confidence bound on
/// the success probability (Clopper-Pearson, from passed of counted runs) at `confidence` is at
/// least `success`. With no failure that takes ZeroFailureRuns(success, confidence) runs.
struct Requirement {
  double success = 0.0;  ///< 0 = no requirement
  double confidence = 0.9;
  bool active() const { return success > 0.0; }
};

enum class KeepSeries { kNone, kWorst, kWorstAndFailing };

struct CampaignSpec {
  std::string name = "campaign";
  std::string description;
  std::string base;               ///< built-in scenario name or absolute path
  std::string variant;            ///< fixed variant of the base ("" = none or sampled)
  std::vector<std::string> sets;  ///< "key=value" overrides of every run
  long runs = 1;                  ///< samples per grid point
  std::uint64_t seed = 1;
  std::vector<ParameterSpec> parameters;
  std::vector<GridAxis> grid;
  std::vector<std::string> group_by;
  int worst_count = 3;
  std::vector<std::string> worst_metrics = {"max_position_error", "passivity_margin"};
  KeepSeries keep_series = KeepSeries::kWorstAndFailing;
  StopRule stop;
  std::vector<RateSpec> rates;
  Requirement require;
  std::string source;  ///< spec file or "builtin:NAME"

  /// Grid points (1 without a grid).
  long grid_points() const;
  /// Every run of the campaign: grid_points() x runs.
  long total_runs() const;
  /// Hash of everything that decides the runs' results (name, RunsYaml and the resolved base
  /// scenario): a run log is only continued by a campaign of the same hash.
  std::string Hash() const;
  /// The part of the spec that defines the runs: base, variant, set, runs, seed, parameters,
  /// grid (YAML).
  std::string RunsYaml() const;
  /// The spec as YAML (canonical: loading it gives the same spec and hash).
  std::string ToYaml() const;
};

/// Loads a spec file, or a built-in campaign (campaigns/NAME.yaml) by name. `sets` are extra
/// `key=value` overrides of the base (after the spec's own). Checks the base and every key: a
/// sampled key the scenario schema does not know is an error here, not in run 1000.
CampaignSpec LoadCampaignSpec(const std::string& path_or_name,
                              const std::vector<std::string>& sets = {});
CampaignSpec LoadCampaignSpecString(const std::string& yaml, const std::string& name,
                                    const std::string& base_dir);

/// Names of the built-in campaigns.
std::vector<std::string> BuiltinCampaignNames();

}  // namespace orbitank
