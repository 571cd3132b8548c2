// Campaigns end to end on a cheap spec (tests/data/campaign/small.yaml): the same rows and
// summary whatever the number of jobs, after a torn log, from merged shards; kept runs that
// replay bit for bit from their written scenario.
#include "orbitank/campaign/campaign_runner.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

/// A folder of this test process (runs of other build trees share /tmp).
fs::path Path(const std::string& name) {
  return fs::temp_directory_path() / ("orbitank_campaign_test_" + std::to_string(::getpid())) /
         name;
}
/// The same, emptied.
std::string Dir(const std::string& name) {
  fs::remove_all(Path(name));
  return Path(name).string();
}

std::string Read(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

CampaignSpec Small() {
  return LoadCampaignSpec(std::string(ORBITANK_SOURCE_DIR) + "/tests/data/campaign/small.yaml");
}

CampaignOutcome RunInto(const CampaignSpec& spec, const std::string& dir, int jobs,
                        Shard shard = {}) {
  CampaignOptions o;
  o.out_dir = dir;
  o.jobs = jobs;
  o.shard = shard;
  return RunCampaign(spec, o);
}

/// The rows as logged, without the wall time (the one field a rerun changes).
std::vector<std::string> Results(const std::vector<RunRow>& rows) {
  std::vector<std::string> out;
  for (RunRow r : rows) {
    r.wall_time = 0.0;
    out.push_back(ToJsonLine(r));
  }
  return out;
}

class CampaignRunner : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    spec_ = new CampaignSpec(Small());
    whole_ = new CampaignOutcome(RunInto(*spec_, Dir("whole"), 1));
  }
  static void TearDownTestSuite() {
    delete whole_;
    delete spec_;
  }
  static std::string whole_summary() { return Read(Path("whole") / "summary.json"); }
  static CampaignSpec* spec_;
  static CampaignOutcome* whole_;
};
CampaignSpec* CampaignRunner::spec_ = nullptr;
CampaignOutcome* CampaignRunner::whole_ = nullptr;

TEST_F(CampaignRunner, RunsEveryRunAndKeepsTheWorst) {
  ASSERT_EQ(whole_->rows.size(), 8u);
  EXPECT_EQ(whole_->executed, 8);
  EXPECT_TRUE(whole_->summary.complete);
  EXPECT_EQ(whole_->summary.runs, 8);
  for (const auto& r : whole_->rows) EXPECT_EQ(r.status, "completed") << r.id << r.message;
  EXPECT_FALSE(whole_->summary.kept.empty());
  EXPECT_TRUE(whole_->warnings.empty()) << whole_->warnings.front();
}

TEST_F(CampaignRunner, TwoJobsGiveTheSameRowsAndSummary) {
  const std::string dir = Dir("jobs2");
  const CampaignOutcome two = RunInto(*spec_, dir, 2);
  EXPECT_EQ(Results(two.rows), Results(whole_->rows));
  EXPECT_EQ(Read(fs::path(dir) / "summary.json"), whole_summary());
}

TEST_F(CampaignRunner, ATornLogResumesToTheSameSummary) {
  const std::string dir = Dir("torn");
  fs::create_directories(dir);
  const fs::path whole = Path("whole");
  for (const char* f : {"campaign.json", "spec.yaml"}) fs::copy_file(whole / f, fs::path(dir) / f);
  // Three whole lines and half of the fourth, as a kill during a write leaves them.
  std::istringstream log(Read(whole / "runs.jsonl"));
  std::string line, torn;
  for (int i = 0; i < 3 && std::getline(log, line); ++i) torn += line + "\n";
  std::getline(log, line);
  torn += line.substr(0, line.size() / 2);
  std::ofstream(fs::path(dir) / "runs.jsonl", std::ios::binary) << torn;

  const CampaignOutcome resumed = RunInto(*spec_, dir, 2);
  EXPECT_EQ(resumed.executed, 5);
  EXPECT_EQ(Results(resumed.rows), Results(whole_->rows));
  EXPECT_EQ(Read(fs::path(dir) / "summary.json"), whole_summary());
  // A rerun of a finished folder runs nothing.
  EXPECT_EQ(RunInto(*spec_, dir, 2).executed, 0);
}

TEST_F(CampaignRunner, AnotherSpecIsRefusedInAUsedFolder) {
  CampaignSpec other = *spec_;
  other.seed += 1;
  EXPECT_THROW(RunInto(other, Path("whole").string(), 1), ConfigError);
}

TEST_F(CampaignRunner, ThreeShardsMergeToTheWholeCampaign) {
  std::vector<std::string> dirs;
  long executed = 0;
  for (int i = 0; i < 3; ++i) {
    dirs.push_back(Dir("shard" + std::to_string(i)));
    executed += RunInto(*spec_, dirs.back(), 1, Shard{i, 3}).executed;
  }
  EXPECT_EQ(executed, 8);
  const std::string merged = Dir("merged");
  const CampaignOutcome m = MergeCampaigns(dirs, merged);
  EXPECT_EQ(Results(m.rows), Results(whole_->rows));
  EXPECT_EQ(Read(fs::path(merged) / "summary.json"), whole_summary());
  // A folder of another campaign is not merged in.
  CampaignSpec other = *spec_;
  other.seed += 1;
  const std::string odd = Dir("other");
  RunInto(other, odd, 1, Shard{0, 3});
  dirs.push_back(odd);
  EXPECT_THROW(MergeCampaigns(dirs, Dir("merged2")), ConfigError);
}

TEST_F(CampaignRunner, KeptRunsReplayBitForBitFromTheirWrittenScenario) {
  ASSERT_FALSE(whole_->kept.empty());
  for (const RunResult& kept : whole_->kept) {
    ASSERT_TRUE(fs::exists(kept.csv_path)) << kept.csv_path;
    EXPECT_GT(kept.csv_rows, 10);
    const auto again = LoadScenarioFile(kept.scenario_path);
    ASSERT_EQ(again.size(), 1u);
    const RunResult r = RunScenario(again.front());
    const std::string id = fs::path(kept.out_dir).filename().string();
    const auto row = std::find_if(whole_->rows.begin(), whole_->rows.end(),
                                  [&](const RunRow& x) { return x.id == id; });
    ASSERT_NE(row, whole_->rows.end());
    const NamedValues m = CampaignMetrics(r);
    ASSERT_EQ(m.size(), row->metrics.size());
    for (std::size_t i = 0; i < m.size(); ++i) {
      if (std::isnan(m[i].second)) {
        EXPECT_TRUE(std::isnan(row->metrics[i].second)) << m[i].first;
      } else {
        EXPECT_EQ(m[i].second, row->metrics[i].second) << id << " " << m[i].first;
      }
    }
  }
}

TEST_F(CampaignRunner, EarlyStopIsTheSameForAnyNumberOfJobs) {
  CampaignSpec s = *spec_;
  s.stop.pass_rate_halfwidth = 0.45;  // Wilson interval of 2 of 2 passed: half-width 0.33
  s.stop.min_runs = 2;
  s.stop.every = 2;
  const CampaignOutcome one = RunInto(s, Dir("stop1"), 1), two = RunInto(s, Dir("stop2"), 2);
  EXPECT_EQ(one.summary.planned, 2);
  EXPECT_EQ(one.rows.size(), 2u);
  EXPECT_FALSE(one.summary.stop_reason.empty());
  EXPECT_EQ(Results(one.rows), Results(two.rows));
  EXPECT_EQ(Read(Path("stop1") / "summary.json"), Read(Path("stop2") / "summary.json"));
}

TEST_F(CampaignRunner, RequirementIsJudgedOnTheLowerConfidenceBound) {
  const std::vector<RunRow>& rows = whole_->rows;
  const long n = static_cast<long>(rows.size());
  ASSERT_EQ(whole_->summary.passed, n) << "the small campaign is expected to pass every run";
  CampaignSpec s = *spec_;
  s.require = {0.7, 0.9};  // all n = 8 passed: bound 0.1^(1/8) = 0.750 >= 0.7
  CampaignSummary met = Summarize(s, rows, n);
  EXPECT_TRUE(met.requirement.met);
  EXPECT_NEAR(met.requirement.lower_bound, std::pow(0.1, 1.0 / n), 1e-9);
  EXPECT_EQ(met.requirement.zero_failure_runs, 7);  // 0.7^7 = 0.082 <= 0.1 < 0.7^6
  EXPECT_NE(CampaignSummaryJson(met).find("\"met\": true"), std::string::npos);
  s.require = {0.76, 0.9};
  EXPECT_FALSE(Summarize(s, rows, n).requirement.met);
  // One failure: the bound is the p with P(X >= n - 1 | p) = 0.1, found here by bisection.
  std::vector<RunRow> one_failed = rows;
  one_failed[3].passed = false;
  one_failed[3].status = "failed";
  double lo = 0.0, hi = 1.0;
  for (int i = 0; i < 200; ++i) {
    const double p = 0.5 * (lo + hi);
    const double tail = std::pow(p, n) + n * std::pow(p, n - 1) * (1.0 - p);
    (tail < 0.1 ? lo : hi) = p;
  }
  s.require = {0.6, 0.9};
  const CampaignSummary failed = Summarize(s, one_failed, n);
  EXPECT_NEAR(failed.requirement.lower_bound, lo, 1e-6);
  EXPECT_EQ(failed.requirement.met, lo >= 0.6);
  // No counted run demonstrates nothing.
  EXPECT_FALSE(Summarize(s, {}, n).requirement.met);
  // Without a requirement: nothing judged, null in the summary.
  EXPECT_NE(CampaignSummaryJson(whole_->summary).find("\"requirement\": null"), std::string::npos);
}

TEST(CampaignSpec, ProblemsNameTheFileAndKey) {
  const std::string dir = std::string(ORBITANK_SOURCE_DIR) + "/tests/data/campaign";
  auto error = [&](const std::string& yaml) {
    try {
      LoadCampaignSpecString(yaml, "spec.yaml", dir);
    } catch (const ConfigError& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  EXPECT_NE(error("base: base.yaml\nrunz: 3\n").find("spec.yaml:2: runz: unknown key"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nparameters: {duration: {gauss: [1, 2]}}\n")
                .find("unknown distribution 'gauss'"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nparameters: {duration: {uniform: [2, 1]}}\n")
                .find("parameters.duration.uniform: expected min < max"),
            std::string::npos);
  EXPECT_NE(error("base: nothere.yaml\n").find("scenario file not found"), std::string::npos);
  EXPECT_NE(error("base: base.yaml\nparameters: {$x: {uniform: [1, 2]}}\n")
                .find("$x: a variable no `set` value uses"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nrequire: {success: 1.0}\n")
                .find("require.success: expected a probability in (0, 1)"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nrequire: {confidence: 0.9}\n").find("require.success: missing"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nrequire: {success: 0.9, confidence: 0}\n")
                .find("require.confidence: expected a probability in (0, 1)"),
            std::string::npos);
  EXPECT_NE(error("base: base.yaml\nrequire: {success: 0.9, level: 0.9}\n").find("unknown key"),
            std::string::npos);
  // A key the scenario does not have fails when the spec is loaded (run 0 is resolved).
  const std::string bad = dir + "/bad_key.yaml";
  std::ofstream(bad)
      << "base: base.yaml\nparameters: {plant.perturbation.mass_scale: {uniform: [1, 2]}}\n";
  EXPECT_THROW(LoadCampaignSpec(bad), ConfigError);
  fs::remove(bad);
}

TEST(CampaignSpec, ItsYamlLoadsBackToTheSameHash) {
  const CampaignSpec s = Small();
  const std::string path = Dir("spec") + ".yaml";
  fs::create_directories(fs::path(path).parent_path());
  std::ofstream(path) << s.ToYaml();
  const CampaignSpec t = LoadCampaignSpec(path);
  EXPECT_EQ(t.ToYaml(), s.ToYaml());
  EXPECT_EQ(t.Hash(), s.Hash());
  for (const auto& name : BuiltinCampaignNames()) {
    const CampaignSpec b = LoadCampaignSpec(name);
    EXPECT_GT(b.total_runs(), 1) << name;
  }
}

}  // namespace
}  // namespace orbitank
