// The replay data and pages of a run: decimation to <= 200 Hz, geometry once, page files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <vector>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/report/replay_data.hpp"
#include "orbitank/report/replay_page.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

RunResult ShortRun(const std::string& dir, const std::vector<std::string>& sets = {}) {
  std::vector<std::string> all = {"duration=0.3", "trajectory.start=0.05",
                                  "trajectory.duration=0.2", "trajectory.position=[0, 0.01, 0]",
                                  "output.plots=false",
                                  // the stretched motion ends after 0.3 s: a truncated run is wanted
                                  "thresholds.allow_unexecutable_motion=true"};
  all.insert(all.end(), sets.begin(), sets.end());
  const Scenario s = LoadScenarioString("name: short\n", "short.yaml", "", all).front();
  fs::remove_all(dir);
  RunOptions opt;
  opt.out_dir = dir;
  return RunScenario(s, opt);
}

std::string Urdf() { return std::string(*EmbeddedFile("models/caesar_like.urdf")); }

/// The numbers of the JSON array that follows `"key":` (the first one in the text).
std::vector<double> ArrayAfter(const std::string& text, const std::string& key) {
  const std::size_t at = text.find("\"" + key + "\":[");
  EXPECT_NE(at, std::string::npos) << key;
  std::vector<double> v;
  if (at == std::string::npos) return v;
  const char* p = text.c_str() + at + key.size() + 4;
  while (*p != ']') {
    char* end = nullptr;
    v.push_back(std::strtod(p, &end));
    p = (*end == ',') ? end + 1 : end;
  }
  return v;
}

std::size_t Count(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(ReplayData, DecimatesTo200HzKeepingTheEnds) {
  const RunResult r = ShortRun((fs::temp_directory_path() / "orbitank_replay_test" / "a").string(),
                               {"output.log_rate_hz=1000"});
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  ASSERT_EQ(r.csv_rows, 301);  // 0.3 s at 1 kHz
  const std::string js = ReplayDataScript(r, BuildRobot(r.scenario), Urdf());
  ASSERT_EQ(js.rfind("// orbitank replay data", 0), 0u);
  EXPECT_NE(js.find("window.ORBITANK_REPLAY = {"), std::string::npos);
  const std::vector<double> t = ArrayAfter(js, "t");
  ASSERT_EQ(t.size(), 61u);  // every 5 ms of 0..0.3 s
  EXPECT_EQ(t.front(), 0.0);
  EXPECT_NEAR(t.back(), 0.3, 1e-12);
  for (std::size_t i = 1; i < t.size(); ++i) EXPECT_GE(t[i] - t[i - 1], 1.0 / 200.0 - 1e-9) << i;
  // Geometry once, not per frame: one URDF ('<' escaped), its joints listed once.
  EXPECT_EQ(Count(js, "\\u003crobot name="), 1u);
  EXPECT_EQ(Count(js, "\"joints\":[\"iiwa_joint_1\""), 1u);
  EXPECT_NE(js.find("\"tcp_frame\":"), std::string::npos);
  EXPECT_NE(js.find("{\"t\":0.05,\"label\":\"trajectory start\"}"), std::string::npos);
}

TEST(ReplayData, KeepsEveryRowOfASlowLog) {
  const RunResult r = ShortRun((fs::temp_directory_path() / "orbitank_replay_test" / "b").string(),
                               {"output.log_rate_hz=100"});
  ASSERT_EQ(r.status, RunStatus::kCompleted) << r.message;
  const std::vector<double> t =
      ArrayAfter(ReplayDataScript(r, BuildRobot(r.scenario), Urdf()), "t");
  EXPECT_EQ(static_cast<long>(t.size()), r.csv_rows);
}

TEST(ReplayData, NeedsTheLog) {
  RunResult r = ShortRun((fs::temp_directory_path() / "orbitank_replay_test" / "c").string());
  r.csv_path += ".missing";
  EXPECT_THROW(ReplayDataScript(r, BuildRobot(r.scenario), Urdf()), ConfigError);
}

TEST(ReplayPage, WritesPageAndDataAndSaysWhenTheBundleIsMissing) {
  const fs::path root = fs::temp_directory_path() / "orbitank_replay_test" / "report";
  std::vector<RunResult> runs = {ShortRun((root / "short" / "run").string())};
  const fs::path empty = fs::temp_directory_path() / "orbitank_replay_test" / "no_bundle";
  fs::create_directories(empty);
  ::setenv("ORBITANK_REPLAY_ASSETS", empty.c_str(), 1);
  const std::vector<std::string> warnings = WriteReplayPages(runs, root.string());
  ::unsetenv("ORBITANK_REPLAY_ASSETS");
  ASSERT_EQ(warnings.size(), 1u);
  EXPECT_NE(warnings[0].find("not built"), std::string::npos) << warnings[0];
  EXPECT_EQ(ReplayPagePath(runs[0]), (root / "short" / "run" / "replay.html").string());
  std::ifstream in(ReplayPagePath(runs[0]));
  std::stringstream html;
  html << in.rdbuf();
  // Relative paths only (file:// pages), the data as a script that sets a global.
  EXPECT_NE(html.str().find("<script src=\"replay_data.js\"></script>"), std::string::npos);
  EXPECT_NE(html.str().find("<script src=\"../../assets/orbitank_replay.js\"></script>"),
            std::string::npos);
  EXPECT_TRUE(fs::exists(root / "short" / "run" / "replay_data.js"));
}

TEST(ReplayPage, CopiesTheBundleIntoTheReportAssets) {
  const fs::path root = fs::temp_directory_path() / "orbitank_replay_test" / "report2";
  fs::remove_all(root);
  const fs::path bundle = fs::temp_directory_path() / "orbitank_replay_test" / "bundle";
  fs::create_directories(bundle);
  for (const char* f : {"orbitank_replay.js", "orbitank_replay.css"})
    std::ofstream(bundle / f) << "x";
  std::vector<RunResult> runs = {ShortRun((root / "short" / "run").string())};
  ::setenv("ORBITANK_REPLAY_ASSETS", bundle.c_str(), 1);
  const std::vector<std::string> warnings = WriteReplayPages(runs, root.string());
  ::unsetenv("ORBITANK_REPLAY_ASSETS");
  EXPECT_TRUE(warnings.empty()) << warnings.front();
  EXPECT_TRUE(fs::exists(root / "assets" / "orbitank_replay.js"));
  EXPECT_TRUE(fs::exists(root / "assets" / "orbitank_replay.css"));
}

}  // namespace
}  // namespace orbitank
