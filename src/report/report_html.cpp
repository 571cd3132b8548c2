// index.html: the metrics table with links, then every run's plots.
#include <filesystem>
#include <sstream>

#include "orbitank/report/campaign_page.hpp"
#include "orbitank/report/replay_page.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "report_table.hpp"

namespace orbitank::report {

namespace fs = std::filesystem;

namespace {

const char* kHead =
    "<!DOCTYPE html>\n<html><head><meta charset=\"utf-8\">\n"
    "<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n"
    "<title>orbitank report</title>\n"
    "<style>body{font-family:sans-serif;margin:1.5em;max-width:1400px}table{border-collapse:"
    "collapse;font-size:90%}td,th{border:1px solid #bbb;padding:3px 6px;text-align:right}"
    "td:first-child{text-align:left}.pass{color:#070}.expected{color:#a60}"
    ".fail{color:#b00;font-weight:bold}"
    "img{width:620px;max-width:100%;margin:4px;border:1px solid #ddd}.wide{overflow-x:auto}"
    "nav li{margin:2px 0}nav a.png{font-size:85%;margin-right:.6em}</style></head><body>\n";

const char* VerdictClass(const RunResult& r) {
  if (!r.passed()) return "fail";
  return r.scenario.thresholds.expect_unstable ? "expected" : "pass";
}

std::string Anchor(const RunResult& r) { return "run-" + r.scenario.full_name(); }

std::string PlotAnchor(const RunResult& r, const std::string& png) {
  return Anchor(r) + "-" + fs::path(png).stem().string();
}

/// Scenarios, their runs and each run's plots, linked to where they are in the page.
void Contents(const std::vector<RunResult>& runs, const ReportLayout& layout, std::ostream& h) {
  h << "<nav id=\"contents\"><h2>Contents</h2><ul>\n<li><a href=\"#metrics\">metrics of every "
       "run</a></li>\n";
  for (const auto& name : layout.order) {
    h << "<li><a href=\"#scenario-" << HtmlEscape(name) << "\"><b>" << HtmlEscape(name)
      << "</b></a><ul>\n";
    for (const auto& r : runs) {
      if (r.scenario.name != name) continue;
      h << "<li><a href=\"#" << HtmlEscape(Anchor(r)) << "\">" << HtmlEscape(r.scenario.full_name())
        << "</a> " << Verdict(r) << ":<br>";
      for (const auto& p : r.plots)
        h << "<a class=\"png\" href=\"#" << HtmlEscape(PlotAnchor(r, p)) << "\">"
          << HtmlEscape(fs::path(p).stem().string()) << "</a> ";
      h << "</li>\n";
    }
    if (layout.compare.count(name) != 0)
      h << "<li><a href=\"#compare-" << HtmlEscape(name) << "\">variants side by side</a></li>\n";
    h << "</ul></li>\n";
  }
  h << "</ul></nav>\n";
}

void Table(const std::vector<RunResult>& runs, std::ostream& h) {
  h << "<h2 id=\"metrics\">Metrics</h2>\n<div "
       "class=\"wide\"><table><tr><th>run</th><th>status</th>";
  for (const auto& c : MetricColumns()) h << "<th>" << HtmlEscape(c.header) << "</th>";
  h << "</tr>\n";
  for (const auto& r : runs) {
    h << "<tr><td><a href=\"#" << Anchor(r) << "\">" << HtmlEscape(r.scenario.full_name())
      << "</a></td><td class=\"" << VerdictClass(r) << "\">" << Verdict(r) << "</td>";
    for (const auto& c : MetricColumns()) h << "<td>" << HtmlEscape(c.value(r)) << "</td>";
    h << "</tr>\n";
  }
  h << "</table></div>\n";
}

void Run(const RunResult& r, const std::string& root, std::ostream& h) {
  h << "<h3 id=\"" << HtmlEscape(Anchor(r)) << "\">" << HtmlEscape(r.scenario.full_name()) << " - "
    << Verdict(r) << "</h3>\n";
  h << "<p>" << HtmlEscape(r.scenario.description) << "<br>" << HtmlEscape(MetricsLine(r));
  const std::string failed = FailedChecks(r);
  if (!failed.empty()) h << "<br><span class=\"fail\">failed: " << HtmlEscape(failed) << "</span>";
  if (!r.message.empty()) h << "<br><span class=\"fail\">" << HtmlEscape(r.message) << "</span>";
  h << "<br><a href=\"" << RelPath(r.csv_path, root) << "\">CSV</a> | <a href=\""
    << RelPath(r.summary_path, root) << "\">summary.json</a> | <a href=\""
    << RelPath(r.scenario_path, root) << "\">scenario.yaml</a>";
  if (fs::exists(ReplayPagePath(r)))
    h << " | <a href=\"" << RelPath(ReplayPagePath(r), root) << "\"><b>3D replay</b></a>";
  h << "</p>\n";
  for (const auto& p : r.plots)
    h << "<a id=\"" << HtmlEscape(PlotAnchor(r, p)) << "\" href=\"" << RelPath(p, root)
      << "\"><img src=\"" << RelPath(p, root) << "\" alt=\"" << fs::path(p).filename().string()
      << "\"></a>\n";
}

}  // namespace

void WriteHtml(const std::vector<RunResult>& runs, const ReportLayout& layout,
               const std::string& command, const std::string& root) {
  std::ostringstream h;
  h << kHead << "<h1>orbitank report</h1>\n<p>Produced by <code>" << HtmlEscape(command)
    << "</code>: " << VerdictTally(runs) << ". See also <a href=\"report.md\">report.md</a> and "
    << "<a href=\"summary.json\">summary.json</a>.</p>\n";
  const std::vector<std::string> campaigns = CampaignPagesUnder(root);
  if (!campaigns.empty()) {
    h << "<p>Campaigns (Monte Carlo, docs/campaigns.md):";
    for (const auto& c : campaigns)
      h << " <a href=\"" << RelPath(c, root) << "\">"
        << HtmlEscape(fs::path(c).parent_path().filename().string()) << "</a>";
    h << "</p>\n";
  }
  Contents(runs, layout, h);
  Table(runs, h);
  for (const auto& name : layout.order) {
    h << "<h2 id=\"scenario-" << HtmlEscape(name) << "\">" << HtmlEscape(name) << "</h2>\n";
    for (const auto& r : runs)
      if (r.scenario.name == name) Run(r, root, h);
    const auto it = layout.compare.find(name);
    if (it != layout.compare.end()) {
      h << "<h3 id=\"compare-" << HtmlEscape(name) << "\">" << HtmlEscape(name)
        << ": variants side by side</h3>\n";
      for (const auto& p : it->second)
        h << "<a href=\"" << RelPath(p, root) << "\"><img src=\"" << RelPath(p, root)
          << "\"></a>\n";
    }
  }
  h << "</body></html>\n";
  WriteFile((fs::path(root) / "index.html").string(), h.str());
}

}  // namespace orbitank::report
