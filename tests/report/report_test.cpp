// The report of a set of runs is written: index.html, report.md, summary.json, and the plots
// of each run and the overlays of the variants (plots only if gnuplot exists).
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <unistd.h>

#include "orbitank/report/report.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

/// A short free-motion scenario.
Scenario Short(const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"duration=0.6", "trajectory.start=0.1", "trajectory.duration=0.5",
                                  "trajectory.position=[0, 0.01, 0]"};
  all.insert(all.end(), sets.begin(), sets.end());
  return LoadScenarioString("name: short\n", "short.yaml", "", all).front();
}

TEST(Report, WritesIndexReportAndSummary) {
  // Per process: test runs of other build trees on the same machine share the temp folder.
  const fs::path root = fs::temp_directory_path() / "orbitank_report_test" /
                        std::to_string(static_cast<long>(getpid()));
  fs::remove_all(root);
  std::vector<RunResult> runs;
  for (const char* v : {"a", "b"}) {
    Scenario s = Short({std::string("seed=") + (v[0] == 'a' ? "1" : "2")});
    s.variant = v;
    RunOptions opt;
    opt.out_dir = (root / "short" / v).string();
    runs.push_back(RunScenario(s, opt));
    WriteRunPlots(&runs.back());
  }
  std::vector<std::string> warnings;
  WriteReport(runs, ReportInfo{root.string(), "orbitank run test", 1.0}, &warnings);
  for (const char* f : {"index.html", "report.md", "summary.json"})
    EXPECT_TRUE(fs::exists(root / f)) << f;
  std::ifstream md(root / "report.md");
  std::stringstream ss;
  ss << md.rdbuf();
  EXPECT_NE(ss.str().find("| short/a |"), std::string::npos);
  if (GnuplotAvailable()) {
    EXPECT_TRUE(fs::exists(root / "short" / "a" / "translation_errors.png"));
    EXPECT_TRUE(fs::exists(root / "short" / "a" / "tank_energy.png"));
    EXPECT_TRUE(fs::exists(root / "short" / "compare_position_error.png"));
    EXPECT_GE(runs[0].plots.size(), 8u);
  } else {
    EXPECT_TRUE(runs[0].plots.empty());
  }
}

}  // namespace
}  // namespace orbitank
