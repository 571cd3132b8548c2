// report.md: the metrics table, every run's checks and plots, and the paper's figures next to
// ours.
#include <filesystem>
#include <sstream>

#include "orbitank/report/campaign_page.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "report_table.hpp"

namespace orbitank::report {

namespace fs = std::filesystem;

namespace {

std::string FileName(const std::string& path) { return fs::path(path).filename().string(); }

bool IsPaperFigure(const std::string& png) { return FileName(png).rfind("fig", 0) == 0; }

void Table(const std::vector<RunResult>& runs, std::ostream& md) {
  md << "| run | status |";
  for (const auto& c : MetricColumns()) md << " " << c.header << " |";
  md << "\n|---|---|";
  for (std::size_t i = 0; i < MetricColumns().size(); ++i) md << "---|";
  md << "\n";
  for (const auto& r : runs) {
    md << "| " << r.scenario.full_name() << " | " << Verdict(r) << " |";
    for (const auto& c : MetricColumns()) md << " " << c.value(r) << " |";
    md << "\n";
  }
  md << "\n";
}

/// The paper's figure next to ours, then the other plots.
void Plots(const RunResult& r, const std::string& root, std::ostream& md) {
  const std::string paper = PaperStatement(r.scenario);
  std::vector<std::string> figs;
  for (const auto& p : r.plots)
    if (IsPaperFigure(p)) figs.push_back(p);
  if (!paper.empty() && !figs.empty()) {
    md << "| paper | orbitank |\n|---|---|\n";
    for (const auto& f : figs) {
      const std::string fn = FileName(f);
      const std::string which = fn.find("fig3") == 0   ? "Fig. 3: damped step, zeta = 0.7 design"
                                : fn.find("fig4") == 0 ? "Fig. 4: desired point-to-point trajectory"
                                                       : "Fig. 5: translation errors ~1 cm";
      md << "| " << which << " | ![](" << RelPath(f, root) << ") |\n";
    }
    md << "\n";
  }
  for (const auto& p : r.plots) {
    if (IsPaperFigure(p) && !paper.empty()) continue;
    md << "![" << FileName(p) << "](" << RelPath(p, root) << ")\n";
  }
  md << "\n";
}

void Run(const RunResult& r, const std::string& root, std::ostream& md) {
  md << "### " << r.scenario.full_name() << ": " << Verdict(r) << "\n\n";
  md << "- metrics: " << MetricsLine(r) << "\n";
  if (!r.message.empty())
    md << "- stopped early: " << r.message << " (the CSV is truncated there)\n";
  if (r.trajectory_stretch > 1.0 + 1e-9)
    md << "- trajectory stretched x" << FormatFixed(r.trajectory_stretch, 1.0, 2)
       << " to respect the velocity limits\n";
  for (const auto& c : r.checks)
    md << "- " << (c.pass ? "pass" : "**FAIL**") << ": " << c.metric << " = "
       << FormatFixed(c.value, 1.0, 6) << " " << c.op << " " << FormatFixed(c.limit, 1.0, 6)
       << "\n";
  md << "- files: `" << RelPath(r.csv_path, root) << "`, `" << RelPath(r.scenario_path, root)
     << "`\n\n";
  Plots(r, root, md);
}

}  // namespace

void WriteMarkdown(const std::vector<RunResult>& runs, const ReportLayout& layout,
                   const std::string& command, double total_wall_time, const std::string& root) {
  std::ostringstream md;
  md << "# orbitank report\n\nProduced by `" << command << "` (" << VerdictTally(runs)
     << ", wall time " << FormatFixed(total_wall_time, 1.0, 1) << " s).\n\n";
  md << "Paper: Le Tien (2018), JCSC 34(1); Sec. 5 reports a step response (Fig. 3), a "
        "point-to-point trajectory (Fig. 4) and its translation errors (Fig. 5, ~1 cm). Metrics "
        "are defined in docs/scenarios.md; position errors are ground truth (plant TCP vs "
        "desired).\n\n";
  for (const auto& c : CampaignPagesUnder(root))
    md << "Campaign: [" << fs::path(c).parent_path().filename().string() << "](" << RelPath(c, root)
       << ") (summary.md next to it).\n\n";
  Table(runs, md);
  for (const auto& name : layout.order) {
    md << "## " << name << "\n\n";
    bool first = true;
    for (const auto& r : runs) {
      if (r.scenario.name != name) continue;
      if (first) {
        md << r.scenario.description << "\n\n";
        const std::string paper = PaperStatement(r.scenario);
        if (!paper.empty()) md << "**Paper:** " << paper << ".\n\n";
        first = false;
      }
      Run(r, root, md);
    }
    const auto it = layout.compare.find(name);
    if (it != layout.compare.end()) {
      md << "### variants side by side\n\n";
      for (const auto& p : it->second) md << "![](" << RelPath(p, root) << ")\n";
      md << "\n";
    }
  }
  WriteFile((fs::path(root) / "report.md").string(), md.str());
}

}  // namespace orbitank::report
