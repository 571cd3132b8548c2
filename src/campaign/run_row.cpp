#include "orbitank/campaign/run_row.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <cstdlib>
#include <limits>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/common/json_text.hpp"
#include "orbitank/scenario/applied_values.hpp"

namespace orbitank {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

double Find(const NamedValues& v, const std::string& name) {
  for (const auto& [k, x] : v)
    if (k == name) return x;
  return kNaN;
}

void JsonValues(std::ostream& o, const char* key, const NamedValues& v) {
  o << ",\"" << key << "\":{";
  for (std::size_t i = 0; i < v.size(); ++i)
    o << (i ? "," : "") << JsonString(v[i].first) << ":" << JsonNumber(v[i].second, 17);
  o << "}";
}

NamedValues ReadValues(const YAML::Node& n) {
  NamedValues out;
  for (const auto& kv : n)
    out.emplace_back(kv.first.Scalar(), kv.second.IsNull() ? kNaN : kv.second.as<double>());
  return out;
}

std::string CsvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string o = "\"";
  for (const char c : s) o += c == '"' ? std::string("\"\"") : std::string(1, c == '\n' ? ' ' : c);
  return o + "\"";
}

std::string CsvNumber(double v) { return std::isfinite(v) ? JsonNumber(v, 17) : ""; }

}  // namespace

double RunRow::Metric(const std::string& name) const { return Find(metrics, name); }
double RunRow::Applied(const std::string& name) const { return Find(applied, name); }

std::string RunRow::ParamText(const std::string& key) const {
  for (const auto& p : params)
    if (p.key == key) return p.value;
  return "";
}

double RunRow::Param(const std::string& key) const {
  const std::string t = ParamText(key);
  if (t.empty()) return kNaN;
  char* end = nullptr;
  const double v = std::strtod(t.c_str(), &end);
  return (end != nullptr && *end == '\0') ? v : kNaN;
}

std::string RunRow::Verdict() const {
  if (passed) return "PASS";
  return status == "completed" ? "FAIL" : status;
}

std::string ToJsonLine(const RunRow& r) {
  std::ostringstream o;
  o << "{\"index\":" << r.index << ",\"id\":" << JsonString(r.id) << ",\"seed\":\"" << r.seed
    << "\",\"status\":" << JsonString(r.status) << ",\"passed\":" << (r.passed ? "true" : "false")
    << ",\"wall_time\":" << JsonNumber(r.wall_time, 6) << ",\"message\":" << JsonString(r.message)
    << ",\"failed_checks\":[";
  for (std::size_t i = 0; i < r.failed_checks.size(); ++i)
    o << (i ? "," : "") << JsonString(r.failed_checks[i]);
  o << "],\"params\":{";
  for (std::size_t i = 0; i < r.params.size(); ++i)
    o << (i ? "," : "") << JsonString(r.params[i].key) << ":" << JsonString(r.params[i].value);
  o << "}";
  JsonValues(o, "applied", r.applied);
  JsonValues(o, "metrics", r.metrics);
  o << "}";
  return o.str();
}

RunRow RunRowFromJson(const std::string& line, const std::string& where) {
  try {
    const YAML::Node n = YAML::Load(line);
    if (!n.IsMap() || !n["index"] || !n["metrics"]) throw ConfigError(where + ": not a run row");
    RunRow r;
    r.index = n["index"].as<long>();
    r.id = n["id"].as<std::string>();
    r.seed = std::stoull(n["seed"].as<std::string>());
    r.status = n["status"].as<std::string>();
    r.passed = n["passed"].as<bool>();
    r.wall_time = n["wall_time"].IsNull() ? 0.0 : n["wall_time"].as<double>();
    r.message = n["message"].as<std::string>();
    for (const auto& c : n["failed_checks"]) r.failed_checks.push_back(c.as<std::string>());
    for (const auto& kv : n["params"])
      r.params.push_back({kv.first.Scalar(), kv.second.as<std::string>()});
    r.applied = ReadValues(n["applied"]);
    r.metrics = ReadValues(n["metrics"]);
    return r;
  } catch (const YAML::Exception& e) {
    throw ConfigError(where + ": not a run row: " + e.what());
  } catch (const std::logic_error& e) {
    throw ConfigError(where + ": not a run row: " + e.what());
  }
}

std::string CsvHeader(const CampaignSpec& spec) {
  std::ostringstream o;
  o << "index,id,seed,status,verdict,wall_time";
  for (const auto& a : spec.grid) o << "," << CsvField(a.key);
  for (const auto& p : spec.parameters) o << "," << CsvField(p.key);
  for (const auto& a : AppliedValueNames()) o << ",applied." << a;
  for (const auto& m : CampaignMetricNames()) o << "," << m;
  o << ",failed_checks,message\n";
  return o.str();
}

std::string CsvLine(const CampaignSpec& spec, const RunRow& r) {
  std::ostringstream o;
  o << r.index << "," << r.id << "," << r.seed << "," << r.status << "," << r.Verdict() << ","
    << JsonNumber(r.wall_time, 6);
  for (const auto& a : spec.grid) o << "," << CsvField(r.ParamText(a.key));
  for (const auto& p : spec.parameters) o << "," << CsvField(r.ParamText(p.key));
  for (const auto& a : AppliedValueNames()) o << "," << CsvNumber(r.Applied(a));
  for (const auto& m : CampaignMetricNames()) o << "," << CsvNumber(r.Metric(m));
  std::string checks;
  for (const auto& c : r.failed_checks) checks += (checks.empty() ? "" : " ") + c;
  o << "," << CsvField(checks) << "," << CsvField(r.message) << "\n";
  return o.str();
}

}  // namespace orbitank
