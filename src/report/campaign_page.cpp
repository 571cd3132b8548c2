// index.html of a campaign folder.
#include "orbitank/report/campaign_page.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign_plots.hpp"
#include "orbitank/common/json_text.hpp"
#include "orbitank/report/plots.hpp"
#include "orbitank/report/replay_page.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "report_table.hpp"

namespace orbitank {

namespace fs = std::filesystem;
using report::HtmlEscape;
using report::RelPath;

namespace {

const char* kHead =
    "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\"><title>orbitank campaign</title>\n"
    "<style>body{font-family:sans-serif;margin:1.5em;max-width:1400px}table{border-collapse:"
    "collapse;font-size:90%;margin:0.5em 0}td,th{border:1px solid #bbb;padding:3px 6px;"
    "text-align:right}td:first-child{text-align:left}img{width:460px;margin:4px;border:1px solid"
    " #ddd}.pass{color:#070}.fail{color:#b00;font-weight:bold}</style></head><body>\n";

std::string Num(double v) { return HtmlEscape(JsonNumber(v, 4)); }

std::string RunLink(long index, const std::string& dir) {
  const std::string id = RunId(index);
  const fs::path page = fs::path(dir) / "runs" / id / "replay.html";
  if (fs::exists(page)) return "<a href=\"runs/" + id + "/replay.html\">" + id + "</a>";
  return id;
}

void Overview(const CampaignSpec& spec, const CampaignSummary& s, const std::string& dir,
              std::ostream& h) {
  h << "<h1>Campaign " << HtmlEscape(s.name) << "</h1>\n<p>" << HtmlEscape(spec.description)
    << "</p>\n<p>Base scenario <code>" << HtmlEscape(spec.base) << "</code>, " << s.runs << " of "
    << s.planned << " runs" << (s.complete ? "" : " (incomplete)");
  if (!s.stop_reason.empty()) h << ", stopped early: " << HtmlEscape(s.stop_reason);
  h << ". Files: <a href=\"runs.csv\">runs.csv</a>, <a href=\"runs.jsonl\">runs.jsonl</a>, "
       "<a href=\"summary.json\">summary.json</a>, <a href=\"summary.md\">summary.md</a>, "
       "<a href=\"spec.yaml\">spec.yaml</a>"
    << (fs::exists(fs::path(dir) / "timing.json") ? ", <a href=\"timing.json\">timing.json</a>"
                                                  : "")
    << ".</p>\n";
  h << "<table><tr><th>passed</th><th>failed</th><th>diverged</th><th>rejected</th>"
       "<th>pass rate</th><th>95 % interval</th><th>success &ge; (90 % conf.)</th>"
       "<th>success &ge; (95 % conf.)</th></tr>\n<tr><td>"
    << s.passed << "</td><td>" << s.failed << "</td><td>" << s.diverged << "</td><td>" << s.errors
    << "</td><td>" << Num(s.runs ? double(s.passed) / s.runs : 0.0) << "</td><td>["
    << Num(s.pass_interval.lo) << ", " << Num(s.pass_interval.hi) << "]</td><td>"
    << Num(s.success_90) << "</td><td>" << Num(s.success_95) << "</td></tr></table>\n";
  if (s.requirement.active)
    h << "<p class=\"" << (s.requirement.met ? "pass" : "fail") << "\">"
      << HtmlEscape(RequirementText(s.requirement)) << "</p>\n";
}

void Rates(const std::vector<RateSummary>& rates, std::ostream& h) {
  for (const auto& r : rates)
    h << HtmlEscape(r.name) << ": " << r.hits << " of " << r.runs << " runs, 95 % ["
      << Num(r.interval.lo) << ", " << Num(r.interval.hi) << "], mean size " << Num(r.mean_hit)
      << "<br>";
}

void Groups(const CampaignSummary& s, std::ostream& h) {
  if (s.groups.empty()) return;
  h << "<h2>Groups</h2>\n<table><tr><th>group</th><th>runs</th><th>passed</th>"
       "<th>95 % interval</th><th>rates</th><th>worst metrics (p50 / p95 / extreme)</th></tr>\n";
  for (const auto& g : s.groups) {
    h << "<tr><td>" << HtmlEscape(g.label) << "</td><td>" << g.runs << "</td><td>" << g.passed
      << "</td><td>[" << Num(g.pass_interval.lo) << ", " << Num(g.pass_interval.hi) << "]</td><td>";
    Rates(g.rates, h);
    h << "</td><td>";
    for (const auto& m : g.metrics)
      h << HtmlEscape(m.name) << ": " << Num(m.p50) << " / " << Num(m.p95) << " / "
        << Num(HigherIsWorse(m.name) ? m.max : m.min) << "<br>";
    h << "</td></tr>\n";
  }
  h << "</table>\n";
}

void MetricTable(const CampaignSummary& s, const std::string& dir, std::ostream& h) {
  h << "<h2>Metrics</h2>\n<table><tr><th>metric</th><th>runs</th><th>min</th><th>p05</th>"
       "<th>p50</th><th>p95</th><th>p99</th><th>max</th><th>worst runs (3D replay)</th></tr>\n";
  for (const auto& m : s.metrics) {
    if (m.count == 0) continue;
    h << "<tr><td>" << HtmlEscape(m.name) << "</td><td>" << m.count << "</td><td>" << Num(m.min)
      << "</td><td>" << Num(m.p05) << "</td><td>" << Num(m.p50) << "</td><td>" << Num(m.p95)
      << "</td><td>" << Num(m.p99) << "</td><td>" << Num(m.max) << "</td><td>";
    for (const long w : m.worst) h << RunLink(w, dir) << " ";
    h << "</td></tr>\n";
  }
  h << "</table>\n";
}

}  // namespace

std::vector<std::string> WriteCampaignPage(const CampaignSpec& spec, CampaignOutcome& out,
                                           const std::string& dir, bool plots) {
  std::vector<std::string> warnings;
  for (const auto& w : WriteReplayPages(out.kept, dir)) warnings.push_back(w);
  std::vector<std::string> pngs;
  if (plots && GnuplotAvailable()) {
    for (auto& r : out.kept) {
      const std::string w = WriteRunPlots(&r);
      if (!w.empty()) warnings.push_back(w);
    }
    std::string w;
    pngs = report::WriteCampaignPlots(spec, out, dir, &w);
    if (!w.empty()) warnings.push_back(w);
  }
  std::ostringstream h;
  h << kHead;
  Overview(spec, out.summary, dir, h);
  if (!out.summary.rates.empty()) {
    h << "<h2>Rates</h2><p>";
    Rates(out.summary.rates, h);
    h << "</p>\n";
  }
  Groups(out.summary, h);
  MetricTable(out.summary, dir, h);
  if (!out.kept.empty()) {
    h << "<h2>Kept runs (time series, 3D replay)</h2>\n<p>";
    for (const auto& r : out.kept)
      h << "<a href=\"" << RelPath(r.out_dir, dir) << "/\">"
        << HtmlEscape(fs::path(r.out_dir).filename().string()) << "</a> (" << Verdict(r) << ") ";
    h << "</p>\n";
  }
  if (!pngs.empty()) {
    h << "<h2>Plots</h2>\n";
    for (const auto& p : pngs)
      h << "<a href=\"" << RelPath(p, dir) << "\"><img src=\"" << RelPath(p, dir) << "\" alt=\""
        << HtmlEscape(fs::path(p).stem().string()) << "\"></a>\n";
  }
  h << "</body></html>\n";
  std::ofstream f(fs::path(dir) / "index.html");
  f << h.str();
  if (!f) warnings.push_back(dir + "/index.html: cannot write");
  return warnings;
}

std::vector<std::string> CampaignPagesUnder(const std::string& root) {
  std::vector<std::string> out;
  std::error_code ec;
  const fs::path dir = fs::path(root) / "campaigns";
  if (!fs::is_directory(dir, ec)) return out;
  for (const auto& e : fs::directory_iterator(dir, ec))
    if (fs::exists(e.path() / "index.html")) out.push_back((e.path() / "index.html").string());
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace orbitank
