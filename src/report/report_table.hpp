#pragma once
// Internal to the report library: what report.md and index.html both show of a run.
#include <map>
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank::report {

/// One column of the metrics table.
struct Column {
  const char* header;
  std::string (*value)(const RunResult&);
};
const std::vector<Column>& MetricColumns();

/// "metric = value (limit op limit); ..." of the failed checks, "" if none failed.
std::string FailedChecks(const RunResult& r);

/// What the paper reports for a scenario's figure ("" if it has none).
std::string PaperStatement(const Scenario& s);

/// s with <, >, & and " escaped for HTML text and attribute values.
std::string HtmlEscape(const std::string& s);

/// path relative to root (path itself if it cannot be made relative).
std::string RelPath(const std::string& path, const std::string& root);

/// The runs grouped by scenario name, in the order of first appearance, and the overlay plots
/// of each scenario with several variants.
struct ReportLayout {
  std::vector<std::string> order;
  std::map<std::string, std::vector<std::string>> compare;  ///< scenario -> PNG paths
};

void WriteMarkdown(const std::vector<RunResult>& runs, const ReportLayout& layout,
                   const std::string& command, double total_wall_time, const std::string& root);
void WriteHtml(const std::vector<RunResult>& runs, const ReportLayout& layout,
               const std::string& command, const std::string& root);

void WriteFile(const std::string& path, const std::string& text);

}  // namespace orbitank::report
