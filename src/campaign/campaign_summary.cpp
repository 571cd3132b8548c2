#include "orbitank/campaign/campaign_summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>
#include <sstream>

#include "orbitank/common/json_text.hpp"

namespace orbitank {

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

bool Counts(const RunRow& r) { return r.status != "error"; }

MetricSummary SummarizeMetric(const std::string& name, const std::vector<const RunRow*>& rows,
                              int worst_count) {
  MetricSummary m;
  m.name = name;
  std::vector<std::pair<double, long>> v;
  for (const RunRow* r : rows) {
    const double x = r->Metric(name);
    if (std::isfinite(x)) v.emplace_back(x, r->index);
  }
  m.count = static_cast<long>(v.size());
  std::sort(v.begin(), v.end());
  std::vector<double> x(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) x[i] = v[i].first;
  m.min = x.empty() ? kNaN : x.front();
  m.max = x.empty() ? kNaN : x.back();
  m.p05 = Quantile(x, 0.05);
  m.p50 = Quantile(x, 0.50);
  m.p95 = Quantile(x, 0.95);
  m.p99 = Quantile(x, 0.99);
  m.mean =
      x.empty() ? kNaN : std::accumulate(x.begin(), x.end(), 0.0) / static_cast<double>(x.size());
  // Worst first; ties by the lower index.
  std::stable_sort(v.begin(), v.end(), [&](const auto& a, const auto& b) {
    if (a.first != b.first) return HigherIsWorse(name) ? a.first > b.first : a.first < b.first;
    return a.second < b.second;
  });
  for (std::size_t i = 0; i < v.size() && static_cast<int>(i) < worst_count; ++i)
    m.worst.push_back(v[i].second);
  return m;
}

RateSummary SummarizeRate(const RateSpec& spec, const std::vector<const RunRow*>& rows) {
  RateSummary r;
  r.name = spec.name;
  double sum = 0.0;
  for (const RunRow* row : rows) {
    const double x = row->Metric(spec.metric);
    if (!std::isfinite(x)) continue;
    ++r.runs;
    if ((spec.below && x < *spec.below) || (spec.above && x > *spec.above)) {
      ++r.hits;
      sum += x;
    }
  }
  r.interval = WilsonInterval(r.hits, r.runs);
  r.mean_hit = r.hits > 0 ? sum / static_cast<double>(r.hits) : kNaN;
  return r;
}

std::string Json(double v) { return JsonNumber(v, 9); }

void MetricJson(std::ostream& o, const MetricSummary& m, const char* indent) {
  o << indent << JsonString(m.name) << ": {\"count\": " << m.count << ", \"min\": " << Json(m.min)
    << ", \"p05\": " << Json(m.p05) << ", \"p50\": " << Json(m.p50) << ", \"p95\": " << Json(m.p95)
    << ", \"p99\": " << Json(m.p99) << ", \"max\": " << Json(m.max)
    << ", \"mean\": " << Json(m.mean) << ", \"worst\": [";
  for (std::size_t i = 0; i < m.worst.size(); ++i) o << (i ? ", " : "") << m.worst[i];
  o << "]}";
}

void RatesJson(std::ostream& o, const std::vector<RateSummary>& rates) {
  o << "[";
  for (std::size_t i = 0; i < rates.size(); ++i) {
    const auto& r = rates[i];
    o << (i ? ", " : "") << "{\"name\": " << JsonString(r.name) << ", \"hits\": " << r.hits
      << ", \"runs\": " << r.runs << ", \"rate\": " << Json(r.runs ? double(r.hits) / r.runs : kNaN)
      << ", \"ci95\": [" << Json(r.interval.lo) << ", " << Json(r.interval.hi)
      << "], \"mean_hit\": " << Json(r.mean_hit) << "}";
  }
  o << "]";
}

}  // namespace

CampaignSummary Summarize(const CampaignSpec& spec, const std::vector<RunRow>& rows, long planned) {
  CampaignSummary s;
  s.name = spec.name;
  s.hash = spec.Hash();
  s.planned = planned;
  std::vector<const RunRow*> counted;
  for (const auto& r : rows) {
    if (r.status == "error") ++s.errors;
    if (!Counts(r)) continue;
    counted.push_back(&r);
    ++s.runs;
    if (r.passed)
      ++s.passed;
    else if (r.status == "diverged")
      ++s.diverged;
    else
      ++s.failed;
  }
  s.complete = static_cast<long>(rows.size()) == planned;
  s.pass_interval = WilsonInterval(s.passed, s.runs);
  s.success_90 = SuccessLowerBound(s.passed, s.runs, 0.90);
  s.success_95 = SuccessLowerBound(s.passed, s.runs, 0.95);
  if (spec.require.active()) {
    auto& q = s.requirement;
    q.active = true;
    q.success = spec.require.success;
    q.confidence = spec.require.confidence;
    q.lower_bound = SuccessLowerBound(s.passed, s.runs, q.confidence);
    q.zero_failure_runs = ZeroFailureRuns(q.success, q.confidence);
    // No counted run demonstrates nothing (the bound of 0 of 0 is not a pass).
    q.met = s.runs > 0 && q.lower_bound >= q.success;
  }
  for (const auto& name : CampaignMetricNames()) {
    const bool worst = std::find(spec.worst_metrics.begin(), spec.worst_metrics.end(), name) !=
                       spec.worst_metrics.end();
    s.metrics.push_back(SummarizeMetric(name, counted, worst ? spec.worst_count : 0));
  }
  for (const auto& rate : spec.rates) s.rates.push_back(SummarizeRate(rate, counted));
  if (!spec.group_by.empty()) {
    std::map<std::string, std::vector<const RunRow*>> groups;
    for (const RunRow* r : counted) {
      std::string label;
      for (const auto& k : spec.group_by)
        label += (label.empty() ? "" : ", ") + k + "=" + r->ParamText(k);
      groups[label].push_back(r);
    }
    for (const auto& [label, members] : groups) {
      GroupSummary g;
      g.label = label;
      g.runs = static_cast<long>(members.size());
      for (const RunRow* r : members) g.passed += r->passed ? 1 : 0;
      g.pass_interval = WilsonInterval(g.passed, g.runs);
      for (const auto& rate : spec.rates) g.rates.push_back(SummarizeRate(rate, members));
      for (const auto& m : spec.worst_metrics) g.metrics.push_back(SummarizeMetric(m, members, 0));
      s.groups.push_back(std::move(g));
    }
  }
  return s;
}

std::vector<long> KeptRuns(const CampaignSpec& spec, const CampaignSummary& summary,
                           const std::vector<RunRow>& rows, std::size_t max_failing) {
  std::vector<long> kept;
  if (spec.keep_series == KeepSeries::kNone) return kept;
  for (const auto& m : summary.metrics) kept.insert(kept.end(), m.worst.begin(), m.worst.end());
  if (spec.keep_series == KeepSeries::kWorstAndFailing) {
    std::size_t n = 0;
    for (const auto& r : rows)
      if (!r.passed && r.status != "error" && n++ < max_failing) kept.push_back(r.index);
  }
  std::sort(kept.begin(), kept.end());
  kept.erase(std::unique(kept.begin(), kept.end()), kept.end());
  return kept;
}

std::string RequirementText(const RequirementSummary& r) {
  if (!r.active) return "";
  std::ostringstream o;
  o << "requirement success >= " << Json(r.success) << " at " << Json(r.confidence)
    << " confidence: " << (r.met ? "MET" : "NOT MET") << " (demonstrated >= " << Json(r.lower_bound)
    << "; " << r.zero_failure_runs << " runs without a failure would demonstrate it)";
  return o.str();
}

std::string CampaignSummaryJson(const CampaignSummary& s) {
  std::ostringstream o;
  o << "{\n  \"campaign\": " << JsonString(s.name) << ",\n  \"hash\": " << JsonString(s.hash)
    << ",\n  \"planned\": " << s.planned << ",\n  \"complete\": " << (s.complete ? "true" : "false")
    << ",\n  \"stop_reason\": " << JsonString(s.stop_reason) << ",\n  \"runs\": " << s.runs
    << ",\n  \"passed\": " << s.passed << ",\n  \"failed\": " << s.failed
    << ",\n  \"diverged\": " << s.diverged << ",\n  \"errors\": " << s.errors
    << ",\n  \"pass_rate\": " << Json(s.runs ? double(s.passed) / s.runs : kNaN)
    << ",\n  \"pass_rate_ci95\": [" << Json(s.pass_interval.lo) << ", " << Json(s.pass_interval.hi)
    << "],\n  \"success_lower_bound\": {\"confidence_90\": " << Json(s.success_90)
    << ", \"confidence_95\": " << Json(s.success_95) << "},\n  \"requirement\": ";
  if (s.requirement.active) {
    const auto& q = s.requirement;
    o << "{\"success\": " << Json(q.success) << ", \"confidence\": " << Json(q.confidence)
      << ", \"lower_bound\": " << Json(q.lower_bound)
      << ", \"zero_failure_runs\": " << q.zero_failure_runs
      << ", \"met\": " << (q.met ? "true" : "false") << "}";
  } else {
    o << "null";
  }
  o << ",\n  \"rates\": ";
  RatesJson(o, s.rates);
  o << ",\n  \"metrics\": {\n";
  for (std::size_t i = 0; i < s.metrics.size(); ++i) {
    MetricJson(o, s.metrics[i], "    ");
    o << (i + 1 < s.metrics.size() ? ",\n" : "\n");
  }
  o << "  },\n  \"groups\": [";
  for (std::size_t i = 0; i < s.groups.size(); ++i) {
    const auto& g = s.groups[i];
    o << (i ? "," : "") << "\n    {\"group\": " << JsonString(g.label) << ", \"runs\": " << g.runs
      << ", \"passed\": " << g.passed << ", \"pass_rate_ci95\": [" << Json(g.pass_interval.lo)
      << ", " << Json(g.pass_interval.hi) << "], \"rates\": ";
    RatesJson(o, g.rates);
    o << ", \"metrics\": {";
    for (std::size_t k = 0; k < g.metrics.size(); ++k) {
      o << (k ? ", " : "");
      MetricJson(o, g.metrics[k], "");
    }
    o << "}}";
  }
  o << (s.groups.empty() ? "],\n" : "\n  ],\n") << "  \"kept_series\": [";
  for (std::size_t i = 0; i < s.kept.size(); ++i)
    o << (i ? ", " : "") << JsonString("runs/" + RunId(s.kept[i]) + "/replay.html");
  o << "]\n}\n";
  return o.str();
}

std::string CampaignSummaryMarkdown(const CampaignSpec& spec, const CampaignSummary& s) {
  std::ostringstream o;
  o << "# Campaign " << s.name << "\n\n" << spec.description << "\n\n";
  o << "- runs: " << s.runs << " of " << s.planned << (s.complete ? "" : " (incomplete)")
    << (s.stop_reason.empty() ? "" : ", stopped early: " + s.stop_reason) << "\n";
  o << "- passed " << s.passed << ", failed " << s.failed << ", diverged " << s.diverged
    << ", rejected configurations " << s.errors << "\n";
  o << "- pass rate " << Json(s.runs ? double(s.passed) / s.runs : kNaN) << ", 95 % interval ["
    << Json(s.pass_interval.lo) << ", " << Json(s.pass_interval.hi) << "]\n";
  o << "- success probability >= " << Json(s.success_90)
    << " at 90 % confidence, >= " << Json(s.success_95) << " at 95 %\n";
  if (s.requirement.active) o << "- " << RequirementText(s.requirement) << "\n";
  o << "\n";
  o << "| metric | runs | min | p05 | p50 | p95 | p99 | max | worst runs |\n"
    << "|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& m : s.metrics) {
    o << "| " << m.name << " | " << m.count << " | " << Json(m.min) << " | " << Json(m.p05) << " | "
      << Json(m.p50) << " | " << Json(m.p95) << " | " << Json(m.p99) << " | " << Json(m.max)
      << " |";
    for (const long w : m.worst) o << " " << RunId(w);
    o << " |\n";
  }
  for (const auto& g : s.groups) {
    o << "\n## " << g.label << "\n\n- passed " << g.passed << " of " << g.runs << ", 95 % ["
      << Json(g.pass_interval.lo) << ", " << Json(g.pass_interval.hi) << "]\n";
    for (const auto& r : g.rates)
      o << "- " << r.name << ": " << r.hits << " of " << r.runs << " runs, 95 % ["
        << Json(r.interval.lo) << ", " << Json(r.interval.hi) << "], mean size " << Json(r.mean_hit)
        << "\n";
    for (const auto& m : g.metrics)
      o << "- " << m.name << ": p50 " << Json(m.p50) << ", p95 " << Json(m.p95) << ", min "
        << Json(m.min) << ", max " << Json(m.max) << "\n";
  }
  return o.str();
}

}  // namespace orbitank
