// Campaign spec files: reading (strict, every problem named by file, line and key), the
// canonical YAML and the hash.
#include "orbitank/campaign/campaign_spec.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include "orbitank/campaign/campaign_metrics.hpp"
#include "orbitank/campaign/sampling.hpp"
#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/json_text.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {

namespace fs = std::filesystem;

namespace {

struct Reader {
  std::string file;

  [[noreturn]] void Fail(const YAML::Node& n, const std::string& key,
                         const std::string& problem) const {
    std::ostringstream o;
    o << file;
    if (n.Mark().line >= 0) o << ":" << n.Mark().line + 1;
    o << ": " << key << ": " << problem;
    throw ConfigError(o.str());
  }
  double Number(const YAML::Node& n, const std::string& key) const {
    try {
      const double v = n.as<double>();
      if (std::isfinite(v)) return v;
    } catch (const YAML::Exception&) {}
    Fail(n, key, "expected a finite number");
  }
  long Integer(const YAML::Node& n, const std::string& key) const {
    try {
      return n.as<long>();
    } catch (const YAML::Exception&) {
      Fail(n, key, "expected an integer");
    }
  }
  std::string Text(const YAML::Node& n, const std::string& key) const {
    if (!n.IsScalar()) Fail(n, key, "expected a string");
    return n.Scalar();
  }
  void Keys(const YAML::Node& n, const std::string& at, const std::set<std::string>& known) const {
    if (!n.IsMap()) Fail(n, at, "expected a map");
    for (const auto& kv : n)
      if (!known.count(kv.first.Scalar()))
        Fail(kv.first, at.empty() ? kv.first.Scalar() : at + "." + kv.first.Scalar(),
             "unknown key");
  }
};

/// A YAML value as the text of a `--set` value (flow style, one line).
std::string ValueText(const YAML::Node& n) {
  if (n.IsScalar()) return n.Scalar();
  YAML::Emitter e;
  e << YAML::Flow << n;
  return e.c_str();
}

std::vector<std::string> ValueList(const Reader& r, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence() || n.size() == 0) r.Fail(n, key, "expected a non-empty list of values");
  std::vector<std::string> out;
  for (const auto& v : n) out.push_back(ValueText(v));
  return out;
}

void ReadRange(const Reader& r, const YAML::Node& n, const std::string& key, ParameterSpec* p) {
  if (!n.IsSequence() || n.size() != 2) r.Fail(n, key, "expected [min, max]");
  p->min = r.Number(n[0], key);
  p->max = r.Number(n[1], key);
  if (!(p->min < p->max) && !(p->kind == DistributionKind::kInteger && p->min == p->max))
    r.Fail(n, key, "expected min < max");
}

ParameterSpec ReadParameter(const Reader& r, const std::string& key, const YAML::Node& n) {
  ParameterSpec p;
  p.key = key;
  const std::string at = "parameters." + key;
  if (!n.IsMap() || n.size() != 1)
    r.Fail(n, at,
           "expected one of {uniform: [a, b]}, {normal: {mean, stddev, min, max}}, "
           "{log_uniform: [a, b]}, {integer: [a, b]}, {choice: [...]}");
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node v = n.begin()->second;
  if (kind == "uniform") {
    p.kind = DistributionKind::kUniform;
    ReadRange(r, v, at + ".uniform", &p);
  } else if (kind == "log_uniform") {
    p.kind = DistributionKind::kLogUniform;
    ReadRange(r, v, at + ".log_uniform", &p);
    if (p.min <= 0.0) r.Fail(v, at + ".log_uniform", "expected 0 < min < max");
  } else if (kind == "integer") {
    p.kind = DistributionKind::kInteger;
    ReadRange(r, v, at + ".integer", &p);
    if (p.min != std::floor(p.min) || p.max != std::floor(p.max))
      r.Fail(v, at + ".integer", "expected integer bounds");
  } else if (kind == "choice") {
    p.kind = DistributionKind::kChoice;
    p.values = ValueList(r, v, at + ".choice");
  } else if (kind == "normal") {
    p.kind = DistributionKind::kNormal;
    r.Keys(v, at + ".normal", {"mean", "stddev", "min", "max"});
    if (!v["mean"] || !v["stddev"]) r.Fail(v, at + ".normal", "needs mean and stddev");
    p.mean = r.Number(v["mean"], at + ".normal.mean");
    p.stddev = r.Number(v["stddev"], at + ".normal.stddev");
    if (p.stddev <= 0.0) r.Fail(v["stddev"], at + ".normal.stddev", "expected > 0");
    p.min = v["min"] ? r.Number(v["min"], at + ".normal.min") : -HUGE_VAL;
    p.max = v["max"] ? r.Number(v["max"], at + ".normal.max") : HUGE_VAL;
    // Rejection sampling needs the bounds to hold a fair share of the mass.
    if (!(p.min < p.max) || p.max < p.mean - 3.0 * p.stddev || p.min > p.mean + 3.0 * p.stddev)
      r.Fail(v, at + ".normal", "min < max must overlap mean +- 3 stddev");
  } else {
    r.Fail(n.begin()->first, at,
           "unknown distribution '" + kind + "' (uniform, normal, log_uniform, integer, choice)");
  }
  return p;
}

void ReadStop(const Reader& r, const YAML::Node& n, StopRule* s) {
  r.Keys(n, "stop",
         {"pass_rate_halfwidth", "metric", "percentile", "metric_halfwidth", "min_runs", "every"});
  if (n["pass_rate_halfwidth"])
    s->pass_rate_halfwidth = r.Number(n["pass_rate_halfwidth"], "stop.pass_rate_halfwidth");
  if (n["metric"]) s->metric = r.Text(n["metric"], "stop.metric");
  if (n["percentile"]) s->percentile = r.Number(n["percentile"], "stop.percentile");
  if (n["metric_halfwidth"])
    s->metric_halfwidth = r.Number(n["metric_halfwidth"], "stop.metric_halfwidth");
  s->min_runs = n["min_runs"] ? r.Integer(n["min_runs"], "stop.min_runs") : 50;
  s->every = n["every"] ? r.Integer(n["every"], "stop.every") : 50;
  if (s->min_runs < 1 || s->every < 1) r.Fail(n, "stop", "min_runs and every must be >= 1");
  if (!(s->percentile > 0.0 && s->percentile < 1.0))
    r.Fail(n, "stop.percentile", "expected a fraction in (0, 1)");
  if (!s->metric.empty() && !IsCampaignMetric(s->metric))
    r.Fail(n["metric"], "stop.metric", "unknown metric '" + s->metric + "'");
  if (!s->metric.empty() && s->metric_halfwidth <= 0.0)
    r.Fail(n, "stop.metric_halfwidth", "expected > 0 with stop.metric");
}

void ReadRequire(const Reader& r, const YAML::Node& n, Requirement* q) {
  r.Keys(n, "require", {"success", "confidence"});
  if (!n["success"]) r.Fail(n, "require.success", "missing (the success probability, e.g. 0.99)");
  q->success = r.Number(n["success"], "require.success");
  if (n["confidence"]) q->confidence = r.Number(n["confidence"], "require.confidence");
  if (!(q->success > 0.0 && q->success < 1.0))
    r.Fail(n["success"], "require.success", "expected a probability in (0, 1)");
  if (!(q->confidence > 0.0 && q->confidence < 1.0))
    r.Fail(n["confidence"] ? n["confidence"] : n, "require.confidence",
           "expected a probability in (0, 1)");
}

void ReadRates(const Reader& r, const YAML::Node& n, std::vector<RateSpec>* rates) {
  if (!n.IsSequence()) r.Fail(n, "rates", "expected a list of {name, metric, below | above}");
  for (const auto& e : n) {
    r.Keys(e, "rates", {"name", "metric", "below", "above"});
    RateSpec s;
    s.name = r.Text(e["name"], "rates.name");
    s.metric = r.Text(e["metric"], "rates.metric");
    if (!IsCampaignMetric(s.metric)) r.Fail(e, "rates.metric", "unknown metric '" + s.metric + "'");
    if (e["below"]) s.below = r.Number(e["below"], "rates.below");
    if (e["above"]) s.above = r.Number(e["above"], "rates.above");
    if (s.below.has_value() == s.above.has_value())
      r.Fail(e, "rates", "give exactly one of below or above");
    rates->push_back(s);
  }
}

void ReadWorst(const Reader& r, const YAML::Node& n, CampaignSpec* s) {
  r.Keys(n, "worst", {"count", "metrics"});
  if (n["count"]) s->worst_count = static_cast<int>(r.Integer(n["count"], "worst.count"));
  if (s->worst_count < 0) r.Fail(n, "worst.count", "expected >= 0");
  if (n["metrics"]) {
    s->worst_metrics = ValueList(r, n["metrics"], "worst.metrics");
    for (const auto& m : s->worst_metrics)
      if (!IsCampaignMetric(m)) r.Fail(n["metrics"], "worst.metrics", "unknown metric '" + m + "'");
  }
}

std::string ResolveBase(const Reader& r, const YAML::Node& n, const std::string& base_dir) {
  const std::string base = r.Text(n, "base");
  const bool file = base.find('/') != std::string::npos || base.ends_with(".yaml");
  if (!file) return base;
  fs::path p(base);
  if (p.is_relative() && !base_dir.empty()) p = fs::path(base_dir) / p;
  if (!fs::exists(p)) r.Fail(n, "base", "scenario file not found: '" + p.string() + "'");
  return fs::absolute(p).lexically_normal().string();
}

void ReadTop(const Reader& r, const YAML::Node& root, const std::string& base_dir,
             CampaignSpec* s) {
  r.Keys(root, "",
         {"name", "description", "base", "variant", "set", "runs", "seed", "parameters", "grid",
          "group_by", "worst", "keep_series", "stop", "rates", "require"});
  if (root["name"]) s->name = r.Text(root["name"], "name");
  if (root["description"]) s->description = r.Text(root["description"], "description");
  if (!root["base"]) r.Fail(root, "base", "missing (a built-in scenario name or a file)");
  s->base = ResolveBase(r, root["base"], base_dir);
  if (root["variant"]) s->variant = r.Text(root["variant"], "variant");
  if (root["set"]) {
    if (!root["set"].IsMap()) r.Fail(root["set"], "set", "expected a map key.path -> value");
    for (const auto& kv : root["set"])
      s->sets.push_back(kv.first.Scalar() + "=" + ValueText(kv.second));
  }
  if (root["runs"]) s->runs = r.Integer(root["runs"], "runs");
  if (s->runs < 1) r.Fail(root["runs"], "runs", "expected >= 1");
  if (root["seed"]) s->seed = root["seed"].as<std::uint64_t>();
  if (root["parameters"]) {
    if (!root["parameters"].IsMap()) r.Fail(root["parameters"], "parameters", "expected a map");
    for (const auto& kv : root["parameters"])
      s->parameters.push_back(ReadParameter(r, kv.first.Scalar(), kv.second));
  }
  if (root["grid"]) {
    if (!root["grid"].IsMap()) r.Fail(root["grid"], "grid", "expected a map key -> values");
    for (const auto& kv : root["grid"])
      s->grid.push_back({kv.first.Scalar(), ValueList(r, kv.second, "grid." + kv.first.Scalar())});
  }
  if (root["group_by"] && !(root["group_by"].IsSequence() && root["group_by"].size() == 0))
    s->group_by = ValueList(r, root["group_by"], "group_by");
  if (root["worst"]) ReadWorst(r, root["worst"], s);
  if (root["keep_series"]) {
    const std::string k = r.Text(root["keep_series"], "keep_series");
    if (k == "none")
      s->keep_series = KeepSeries::kNone;
    else if (k == "worst")
      s->keep_series = KeepSeries::kWorst;
    else if (k == "worst_and_failing")
      s->keep_series = KeepSeries::kWorstAndFailing;
    else
      r.Fail(root["keep_series"], "keep_series", "expected none, worst or worst_and_failing");
  }
  if (root["stop"]) ReadStop(r, root["stop"], &s->stop);
  if (root["rates"]) ReadRates(r, root["rates"], &s->rates);
  if (root["require"]) ReadRequire(r, root["require"], &s->require);
}

/// Every key the campaign varies must be one the scenario reads: the first run is resolved
/// with each parameter at its first possible value, so a typo fails now.
void CheckKeys(const Reader& r, const CampaignSpec& s) {
  std::set<std::string> seen;
  for (const auto& k : s.grid) seen.insert(k.key);
  for (const auto& p : s.parameters)
    if (!seen.insert(p.key).second)
      throw ConfigError(r.file + ": " + p.key + ": varied twice (grid and parameters)");
  for (const auto& g : s.group_by)
    if (!seen.count(g))
      throw ConfigError(r.file + ": group_by: '" + g + "' is not a grid key or parameter");
  // Every variable is used, and every ${...} names one: substituted with dummy values.
  std::string sets;
  for (const auto& t : s.sets) sets += t + "\n";
  std::vector<RunParameter> dummy;
  for (const auto& k : seen)
    if (k.starts_with("$")) {
      const std::string v = k.substr(1);
      if (sets.find("${" + v + "}") == std::string::npos &&
          sets.find("${" + v + "*") == std::string::npos &&
          sets.find("*" + v + "}") == std::string::npos)
        throw ConfigError(r.file + ": " + k + ": a variable no `set` value uses as ${" +
                          k.substr(1) + "}");
      dummy.push_back({k, "1"});
    }
  try {
    Substitute(sets, dummy);
  } catch (const ConfigError& e) {
    throw ConfigError(r.file + ": set: " + e.what());
  }
}

}  // namespace

long CampaignSpec::grid_points() const {
  long n = 1;
  for (const auto& a : grid) n *= static_cast<long>(a.values.size());
  return n;
}

long CampaignSpec::total_runs() const { return grid_points() * runs; }

CampaignSpec LoadCampaignSpecString(const std::string& yaml, const std::string& name,
                                    const std::string& base_dir) {
  YAML::Node root;
  try {
    root = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError(name + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  const Reader r{name};
  CampaignSpec s;
  s.source = name;
  ReadTop(r, root, base_dir, &s);
  CheckKeys(r, s);
  return s;
}

CampaignSpec LoadCampaignSpec(const std::string& path_or_name,
                              const std::vector<std::string>& sets) {
  CampaignSpec s;
  const bool file = fs::exists(path_or_name) || path_or_name.find('/') != std::string::npos ||
                    path_or_name.ends_with(".yaml");
  if (file) {
    std::ifstream in(path_or_name, std::ios::binary);
    ORBITANK_THROW_UNLESS(static_cast<bool>(in), path_or_name, ": campaign file not found");
    std::stringstream text;
    text << in.rdbuf();
    std::string dir = fs::path(path_or_name).parent_path().string();
    s = LoadCampaignSpecString(text.str(), path_or_name, dir.empty() ? "." : dir);
  } else {
    const auto text = EmbeddedFile("campaigns/" + path_or_name + ".yaml");
    ORBITANK_THROW_UNLESS(text.has_value(), "no campaign file or built-in campaign '", path_or_name,
                          "' (built-in: see orbitank campaign --list)");
    s = LoadCampaignSpecString(std::string(*text), "builtin:" + path_or_name, "");
  }
  s.sets.insert(s.sets.end(), sets.begin(), sets.end());
  // A sampled key the scenario does not know, or a variant the base does not have, fails here
  // and not in run 1000: run 0 is resolved now.
  ResolveRun(s, PlanRun(s, 0));
  return s;
}

std::vector<std::string> BuiltinCampaignNames() {
  std::vector<std::string> out;
  for (const auto& e : EmbeddedFiles())
    if (e.path.starts_with("campaigns/") && e.path.ends_with(".yaml"))
      out.emplace_back(e.path.substr(10, e.path.size() - 15));
  return out;
}

namespace {

/// A value text as a YAML flow item (quoted when a plain scalar would break the flow).
std::string Item(const std::string& v) {
  if (v.empty()) return "\"\"";
  if (v.front() == '{' || v.front() == '[') return v;
  return v.find_first_of(",:#{}[]\"'") == std::string::npos ? v : JsonString(v);
}

std::string Items(const std::vector<std::string>& v) {
  std::string o = "[";
  for (std::size_t i = 0; i < v.size(); ++i) o += (i ? ", " : "") + Item(v[i]);
  return o + "]";
}

std::string Distribution(const ParameterSpec& p) {
  std::ostringstream o;
  const char* name = p.kind == DistributionKind::kUniform      ? "uniform"
                     : p.kind == DistributionKind::kLogUniform ? "log_uniform"
                     : p.kind == DistributionKind::kInteger    ? "integer"
                                                               : nullptr;
  if (name != nullptr) {
    o << "{" << name << ": [" << YamlNumber(p.min) << ", " << YamlNumber(p.max) << "]}";
  } else if (p.kind == DistributionKind::kChoice) {
    o << "{choice: " << Items(p.values) << "}";
  } else {
    o << "{normal: {mean: " << YamlNumber(p.mean) << ", stddev: " << YamlNumber(p.stddev);
    if (std::isfinite(p.min)) o << ", min: " << YamlNumber(p.min);
    if (std::isfinite(p.max)) o << ", max: " << YamlNumber(p.max);
    o << "}}";
  }
  return o.str();
}

}  // namespace

std::string CampaignSpec::RunsYaml() const {
  std::ostringstream o;
  o << "base: " << JsonString(base) << "\n";
  if (!variant.empty()) o << "variant: " << JsonString(variant) << "\n";
  o << "set: {";
  for (std::size_t i = 0; i < sets.size(); ++i) {
    const auto eq = sets[i].find('=');
    o << (i ? ", " : "") << JsonString(sets[i].substr(0, eq)) << ": "
      << Item(eq == std::string::npos ? "" : sets[i].substr(eq + 1));
  }
  o << "}\nruns: " << runs << "\nseed: " << seed << "\nparameters:";
  if (parameters.empty()) o << " {}";
  for (const auto& p : parameters) o << "\n  " << JsonString(p.key) << ": " << Distribution(p);
  o << "\ngrid:";
  if (grid.empty()) o << " {}";
  for (const auto& a : grid) o << "\n  " << JsonString(a.key) << ": " << Items(a.values);
  return o.str();
}

std::string CampaignSpec::ToYaml() const {
  // Loadable by LoadCampaignSpec: `campaign merge` reads a folder's spec.yaml back.
  std::ostringstream o;
  o << "name: " << JsonString(name) << "\ndescription: " << JsonString(description) << "\n"
    << RunsYaml();
  o << "\ngroup_by: " << Items(group_by) << "\nworst: {count: " << worst_count
    << ", metrics: " << Items(worst_metrics) << "}\nkeep_series: "
    << (keep_series == KeepSeries::kNone    ? "none"
        : keep_series == KeepSeries::kWorst ? "worst"
                                            : "worst_and_failing")
    << "\n";
  if (stop.active()) {
    o << "stop: {min_runs: " << stop.min_runs << ", every: " << stop.every;
    if (stop.pass_rate_halfwidth > 0.0)
      o << ", pass_rate_halfwidth: " << YamlNumber(stop.pass_rate_halfwidth);
    if (!stop.metric.empty())
      o << ", metric: " << stop.metric << ", percentile: " << YamlNumber(stop.percentile)
        << ", metric_halfwidth: " << YamlNumber(stop.metric_halfwidth);
    o << "}\n";
  }
  o << "rates: [";
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const auto& r = rates[i];
    o << (i ? ", " : "") << "{name: " << JsonString(r.name) << ", metric: " << r.metric << ", "
      << (r.below ? "below: " + YamlNumber(*r.below) : "above: " + YamlNumber(*r.above)) << "}";
  }
  o << "]\n";
  if (require.active())
    o << "require: {success: " << YamlNumber(require.success)
      << ", confidence: " << YamlNumber(require.confidence) << "}\n";
  return o.str();
}

std::string CampaignSpec::Hash() const {
  // The results of the runs depend on their definition (RunsYaml) and on the base scenario as
  // this binary resolves it (a changed built-in scenario starts a new log); the summary's
  // settings (worst, groups, rates, stop, require) do not, and may change between sessions.
  // The version of the sampling rules (sampling.hpp): a change of them starts a new log.
  std::string text = "sampling: 2\nname: " + name + "\n" + RunsYaml();
  for (const auto& sc : LoadScenario(base)) text += ScenarioToYaml(sc);  // sets: in RunsYaml
  char b[20];
  std::snprintf(b, sizeof(b), "%016llx", static_cast<unsigned long long>(Fnv1a(text)));
  return b;
}

}  // namespace orbitank
