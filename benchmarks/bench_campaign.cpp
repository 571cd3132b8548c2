// The per-run overhead of a campaign over the bare simulation: the same runs of robustness_mc
// (reduced to 4), once as a campaign (spec, sampling, resolving each run's scenario, the run
// log with an fsync per row, the tables and summary; no kept series) and once as bare
// RunScenario calls on the scenarios resolved beforehand, both on one thread.
#include <benchmark/benchmark.h>
#include <unistd.h>

#include <filesystem>

#include "orbitank/campaign/campaign_runner.hpp"

namespace {

using namespace orbitank;
namespace fs = std::filesystem;

constexpr long kRuns = 4;

CampaignSpec Spec() {
  CampaignSpec s = LoadCampaignSpec("robustness_mc");
  s.runs = kRuns;
  s.keep_series = KeepSeries::kNone;
  return s;
}

void BM_BareRuns(benchmark::State& st) {
  const CampaignSpec spec = Spec();
  std::vector<Scenario> scenarios;
  for (long i = 0; i < kRuns; ++i) scenarios.push_back(ResolveRun(spec, PlanRun(spec, i)));
  for (auto _ : st)
    for (const auto& s : scenarios) benchmark::DoNotOptimize(RunScenario(s).metrics);
  st.counters["s_per_run"] = benchmark::Counter(
      static_cast<double>(kRuns), benchmark::Counter::kIsIterationInvariantRate |
                                      benchmark::Counter::kInvert);
}

void BM_CampaignRuns(benchmark::State& st) {
  const CampaignSpec spec = Spec();
  const fs::path dir = fs::temp_directory_path() / ("orbitank_bench_campaign_" + std::to_string(getpid()));
  for (auto _ : st) {
    st.PauseTiming();
    fs::remove_all(dir);
    st.ResumeTiming();
    CampaignOptions o;
    o.out_dir = dir.string();
    o.jobs = 1;
    benchmark::DoNotOptimize(RunCampaign(spec, o).summary.runs);
  }
  fs::remove_all(dir);
  st.counters["s_per_run"] = benchmark::Counter(
      static_cast<double>(kRuns), benchmark::Counter::kIsIterationInvariantRate |
                                      benchmark::Counter::kInvert);
}

BENCHMARK(BM_BareRuns)->Unit(benchmark::kSecond)->Iterations(3);
BENCHMARK(BM_CampaignRuns)->Unit(benchmark::kSecond)->Iterations(3);

}  // namespace

BENCHMARK_MAIN();
