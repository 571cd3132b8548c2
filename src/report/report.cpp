#include "orbitank/report/report.hpp"

#include <algorithm>
#include <filesystem>
#include <map>

#include "orbitank/report/replay_page.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "report_table.hpp"

namespace orbitank {

namespace fs = std::filesystem;

namespace {

/// Groups the runs by scenario and draws the overlays of each scenario with several variants.
report::ReportLayout Layout(const std::vector<RunResult>& runs,
                            std::vector<std::string>* warnings) {
  report::ReportLayout layout;
  std::map<std::string, std::vector<const RunResult*>> groups;
  for (const auto& r : runs) {
    if (groups.find(r.scenario.name) == groups.end()) layout.order.push_back(r.scenario.name);
    groups[r.scenario.name].push_back(&r);
  }
  for (const auto& name : layout.order) {
    const auto& g = groups[name];
    if (g.size() < 2 || g.front()->out_dir.empty()) continue;
    // --no-plots (output.plots: false) skips the overlays too.
    if (std::any_of(g.begin(), g.end(),
                    [](const RunResult* r) { return !r->scenario.output.plots; }))
      continue;
    std::string w;
    const std::string dir = fs::path(g.front()->out_dir).parent_path().string();
    layout.compare[name] = WriteComparisonPlots(g, dir, &w);
    if (!w.empty() && warnings != nullptr) warnings->push_back(w);
  }
  return layout;
}

void WriteSummaries(const std::vector<RunResult>& runs, const ReportInfo& info) {
  std::string cmd;
  for (char c : info.command)
    cmd += (c == '"' || c == '\\') ? std::string("\\") + c : std::string(1, c);
  std::string j = "{\n\"command\": \"" + cmd + "\",\n\"runs\": [\n";
  for (std::size_t i = 0; i < runs.size(); ++i) j += (i ? ",\n" : "") + SummaryJson(runs[i]);
  j += "]\n}\n";
  report::WriteFile((fs::path(info.out_dir) / "summary.json").string(), j);
}

}  // namespace

void WriteReport(std::vector<RunResult>& runs, const ReportInfo& info,
                 std::vector<std::string>* warnings) {
  const report::ReportLayout layout = Layout(runs, warnings);
  WriteSummaries(runs, info);
  report::WriteMarkdown(runs, layout, info.command, info.total_wall_time, info.out_dir);
  for (const auto& w : WriteReplayPages(runs, info.out_dir))  // before the HTML that links them
    if (warnings != nullptr) warnings->push_back(w);
  report::WriteHtml(runs, layout, info.command, info.out_dir);
}

}  // namespace orbitank
