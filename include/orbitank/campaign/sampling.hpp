// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The runs of a campaign: run i's grid point, its seed and its drawn values depend only on the
// spec and i, never on the order or the process that runs it. Run i is grid point i mod G and
// sample s = i / G (G grid points): every grid point sees the same samples (common random
// numbers, so grid points compare pairwise). Each parameter has a sub-seed of its own,
// SplitMix64(seed, key, s), so adding or removing a parameter does not change the others'
// draws. The generators are written out here (SplitMix64, Box-Muller), not taken from
// <random>, whose distributions differ between standard libraries (docs/campaigns.md#sampling).
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "orbitank/campaign/campaign_spec.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// One key of one run and its value as YAML text (as a `--set` would give it).
struct RunParameter {
  std::string key, value;
};

struct RunPlan {
  long index = 0;
  std::string id;                    ///< "r000042"
  std::uint64_t seed = 0;            ///< the run's scenario seed (noise, random perturbation)
  std::vector<RunParameter> params;  ///< grid keys, then the sampled ones, in spec order
  std::string variant;               ///< of the base scenario ("" = none)

  /// The `--set` overrides of this run: the spec's, the seed, then the drawn values.
  std::vector<std::string> Overrides(const CampaignSpec& spec) const;
};

/// A 64-bit generator (SplitMix64): the state advances by a constant, the output is mixed.
class SplitMix64 {
 public:
  explicit SplitMix64(std::uint64_t seed) : state_(seed) {}
  std::uint64_t Next();
  /// Uniform in [0, 1) with 53 random bits.
  double Uniform();

 private:
  std::uint64_t state_;
};

/// text with every ${name} replaced by the value of variable $name, and ${name*k} by that
/// value times k, a number or another variable (e.g. one load scaling several wrench
/// components). Throws
/// ConfigError for an unknown variable.
std::string Substitute(const std::string& text, const std::vector<RunParameter>& params);

/// 64-bit FNV-1a hash of a text (key names, spec hashes).
std::uint64_t Fnv1a(std::string_view s);

/// The seed of parameter `key` in sample `index`.
std::uint64_t SubSeed(std::uint64_t seed, std::string_view key, long index);

/// One draw from the distribution with the generator seeded by subseed (text as for --set).
std::string DrawValue(const ParameterSpec& p, std::uint64_t subseed);

/// "r000042"
std::string RunId(long index);

RunPlan PlanRun(const CampaignSpec& spec, long index);

/// The fully resolved scenario of run `plan` (base, overrides, variant). Throws ConfigError if a
/// drawn value is rejected by the scenario's validation.
Scenario ResolveRun(const CampaignSpec& spec, const RunPlan& plan);

}  // namespace orbitank
