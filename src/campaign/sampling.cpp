#include "orbitank/campaign/sampling.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {

namespace {

std::uint64_t Mix(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

/// Standard normal by Box-Muller (two uniforms per draw; u1 in (0, 1]).
double StandardNormal(SplitMix64* g) {
  const double u1 = 1.0 - g->Uniform();
  const double u2 = g->Uniform();
  return std::sqrt(-2.0 * std::log(u1)) * std::cos(2.0 * M_PI * u2);
}

double DrawNormal(const ParameterSpec& p, SplitMix64* g) {
  // Truncated to [min, max] by rejection; the spec loader made sure the interval holds mass.
  for (int i = 0; i < 10000; ++i) {
    const double x = p.mean + p.stddev * StandardNormal(g);
    if (x >= p.min && x <= p.max) return x;
  }
  return std::clamp(p.mean, p.min, p.max);
}

}  // namespace

std::string Substitute(const std::string& text, const std::vector<RunParameter>& params) {
  std::string out;
  std::size_t pos = 0;
  for (auto at = text.find("${"); at != std::string::npos; at = text.find("${", pos)) {
    const auto end = text.find('}', at);
    if (end == std::string::npos) break;
    const std::string ref = text.substr(at + 2, end - at - 2);
    const auto star = ref.find('*');
    std::string name = "$";
    name += ref.substr(0, star);
    const auto p = std::find_if(params.begin(), params.end(),
                                [&](const RunParameter& x) { return x.key == name; });
    ORBITANK_THROW_UNLESS(p != params.end(), "${", ref, "}: no variable ", name);
    std::string value = p->value;
    if (star != std::string::npos) {
      // The factor: a number, or another variable.
      std::string factor = ref.substr(star + 1);
      const auto q = std::find_if(params.begin(), params.end(),
                                  [&](const RunParameter& x) { return x.key == "$" + factor; });
      if (q != params.end()) factor = q->value;
      char* e1 = nullptr;
      char* e2 = nullptr;
      const double x = std::strtod(p->value.c_str(), &e1);
      const double k = std::strtod(factor.c_str(), &e2);
      ORBITANK_THROW_UNLESS(*e1 == '\0' && *e2 == '\0' && !factor.empty(), "${", ref,
                            "}: expected ${name*number} or ${name*name} of numeric variables");
      value = YamlNumber(x * k);
    }
    out += text.substr(pos, at - pos) + value;
    pos = end + 1;
  }
  return out + text.substr(pos);
}

std::uint64_t Fnv1a(std::string_view s) {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (const char c : s) {
    h ^= static_cast<unsigned char>(c);
    h *= 0x100000001b3ULL;
  }
  return h;
}

std::uint64_t SplitMix64::Next() {
  state_ += 0x9e3779b97f4a7c15ULL;
  return Mix(state_);
}

double SplitMix64::Uniform() { return static_cast<double>(Next() >> 11) * 0x1.0p-53; }

std::uint64_t SubSeed(std::uint64_t seed, std::string_view key, long index) {
  return Mix(Mix(seed ^ Mix(Fnv1a(key))) + static_cast<std::uint64_t>(index));
}

std::string DrawValue(const ParameterSpec& p, std::uint64_t subseed) {
  SplitMix64 g(subseed);
  switch (p.kind) {
    case DistributionKind::kUniform:
      return YamlNumber(p.min + (p.max - p.min) * g.Uniform());
    case DistributionKind::kNormal:
      return YamlNumber(DrawNormal(p, &g));
    case DistributionKind::kLogUniform:
      return YamlNumber(std::exp(std::log(p.min) + std::log(p.max / p.min) * g.Uniform()));
    case DistributionKind::kInteger: {
      const auto lo = static_cast<long>(p.min), span = static_cast<long>(p.max) - lo + 1;
      return std::to_string(lo + static_cast<long>(g.Next() % static_cast<std::uint64_t>(span)));
    }
    case DistributionKind::kChoice:
      return p.values[g.Next() % p.values.size()];
  }
  return "";
}

std::string RunId(long index) {
  char b[24];
  std::snprintf(b, sizeof(b), "r%06ld", index);
  return b;
}

std::vector<std::string> RunPlan::Overrides(const CampaignSpec& spec) const {
  std::vector<std::string> o = spec.sets;
  // Variables ($name) are not keys: their values fill ${name} in the spec's `set` values (for
  // values inside lists, e.g. one wrench of several).
  for (auto& text : o) text = Substitute(text, params);
  o.push_back("seed=" + std::to_string(seed));
  for (const auto& p : params)
    if (p.key != "variant" && !p.key.starts_with("$")) o.push_back(p.key + "=" + p.value);
  return o;
}

RunPlan PlanRun(const CampaignSpec& spec, long index) {
  ORBITANK_THROW_UNLESS(index >= 0 && index < spec.total_runs(), spec.source, ": run ", index,
                        " does not exist (", spec.total_runs(), " runs)");
  RunPlan plan;
  plan.index = index;
  plan.id = RunId(index);
  // Draws depend on the sample (index / points), not on the grid point: every grid point sees
  // the same samples (common random numbers, a paired comparison, e.g. tank vs no tank).
  const long sample = index / spec.grid_points();
  plan.seed = SubSeed(spec.seed, "seed", sample);
  plan.variant = spec.variant;
  // Grid points interleave (point = index mod points), so any first n runs cover the grid
  // evenly; the last axis varies fastest.
  long point = index % spec.grid_points();
  std::vector<RunParameter> grid(spec.grid.size());
  for (std::size_t a = spec.grid.size(); a-- > 0;) {
    const auto n = static_cast<long>(spec.grid[a].values.size());
    grid[a] = {spec.grid[a].key, spec.grid[a].values[static_cast<std::size_t>(point % n)]};
    point /= n;
  }
  plan.params = std::move(grid);
  for (const auto& p : spec.parameters)
    plan.params.push_back({p.key, DrawValue(p, SubSeed(spec.seed, p.key, sample))});
  for (const auto& p : plan.params)
    if (p.key == "variant") plan.variant = p.value;
  return plan;
}

Scenario ResolveRun(const CampaignSpec& spec, const RunPlan& plan) {
  std::vector<Scenario> variants = LoadScenario(spec.base, plan.Overrides(spec));
  if (plan.variant.empty()) {
    ORBITANK_THROW_UNLESS(variants.size() == 1, spec.source, ": base '", spec.base, "' has ",
                          variants.size(), " variants: set `variant:` or sample it");
    return std::move(variants.front());
  }
  for (auto& s : variants)
    if (s.variant == plan.variant) return std::move(s);
  throw ConfigError(spec.source + ": variant '" + plan.variant + "': the base '" + spec.base +
                    "' has no such variant");
}

}  // namespace orbitank
