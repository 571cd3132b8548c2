#include "campaign_command.hpp"
#include "interrupt.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <memory>

#include "exit_codes.hpp"
#include "orbitank/campaign/campaign_runner.hpp"
#include "orbitank/campaign/mpi_driver.hpp"
#include "orbitank/campaign/statistics.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/report/campaign_page.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank::cli {

namespace {

/// runs done / total, runs per second, ETA, failures: a bar on a terminal, else a line every 10 s.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool quiet) : quiet_(quiet), tty_(isatty(fileno(stderr)) != 0) {}
  void operator()(const CampaignProgress& p) {
    if (quiet_) return;
    const auto now = std::chrono::steady_clock::now();
    const double since = std::chrono::duration<double>(now - last_).count();
    const bool last = p.done >= p.total;
    if (!last && since < (tty_ ? 0.2 : 10.0)) return;
    last_ = now;
    const double rate = p.wall > 0 ? p.executed / p.wall : 0.0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : 0.0;
    if (tty_) {
      const int width = 30, fill = p.total ? static_cast<int>(width * p.done / p.total) : width;
      std::fprintf(stderr, "\r[%.*s%*s] %ld/%ld runs  %.2f runs/s  ETA %.0f s  %ld failed   ", fill,
                   "##############################", width - fill, "", p.done, p.total, rate, eta,
                   p.failed);
      if (last) std::fprintf(stderr, "\n");
    } else {
      std::fprintf(stderr, "campaign: %ld/%ld runs, %.2f runs/s, ETA %.0f s, %ld failed\n", p.done,
                   p.total, rate, eta, p.failed);
    }
    std::fflush(stderr);
  }

 private:
  bool quiet_, tty_;
  std::chrono::steady_clock::time_point last_{};
};

void PrintSummary(const CampaignSummary& s, const std::string& out) {
  std::cout << "Campaign " << s.name << ": " << s.runs << " of " << s.planned << " runs, "
            << s.passed << " passed, " << s.failed << " failed, " << s.diverged << " diverged, "
            << s.errors << " rejected\n  pass rate 95 % interval [" << s.pass_interval.lo << ", "
            << s.pass_interval.hi << "]; success probability >= " << s.success_90
            << " at 90 % confidence\n";
  if (!s.stop_reason.empty()) std::cout << "  stopped early: " << s.stop_reason << "\n";
  if (s.requirement.active) std::cout << "  " << RequirementText(s.requirement) << "\n";
  std::cout << "  " << out << "/index.html, summary.json, runs.csv\n";
}

/// `--require S` or `--require S@C` (C defaults to the spec's, else 0.9).
void ApplyRequire(const std::string& text, CampaignSpec* spec) {
  const auto at = text.find('@');
  char* end = nullptr;
  const std::string s = text.substr(0, at);
  spec->require.success = std::strtod(s.c_str(), &end);
  bool ok = !s.empty() && *end == '\0';
  if (at != std::string::npos) {
    const std::string c = text.substr(at + 1);
    spec->require.confidence = std::strtod(c.c_str(), &end);
    ok = ok && !c.empty() && *end == '\0';
  }
  const auto& q = spec->require;
  if (!ok || !(q.success > 0.0 && q.success < 1.0) || !(q.confidence > 0.0 && q.confidence < 1.0))
    throw ConfigError("--require: expected SUCCESS or SUCCESS@CONFIDENCE, each in (0, 1), got '" +
                      text + "'");
}

/// The exit code of a finished campaign: 2 when its requirement is not demonstrated.
int RequirementExitCode(const CampaignSummary& s) {
  return s.requirement.active && !s.requirement.met ? kExitFailed : kExitOk;
}

}  // namespace

CampaignCommand::CampaignCommand(CLI::App& app) {
  cmd_ = app.add_subcommand("campaign",
                            "Run a campaign: Monte Carlo and sweeps over scenario keys "
                            "(docs/campaigns.md)");
  cmd_->add_option("spec", spec_, "campaign file or built-in campaign (orbitank campaign list)");
  cmd_->add_option("-o,--out", out_,
                   "campaign folder (default campaign_<name>); a rerun into "
                   "it continues");
  cmd_->add_option("-j,--jobs", jobs_, "threads (default: all cores; under mpirun 1 per rank)");
  cmd_->add_option("--shard", shard_, "run the i-th of N shares (i/N, 0-based; job arrays)");
  cmd_->add_option("--runs", runs_, "override the spec's sample count (per grid point)");
  cmd_->add_option("-s,--set", sets_, "override a key of every run (as for run)")
      ->allow_extra_args(false);
  cmd_->add_option("--print-run", print_run_, "print the resolved scenario of run I and exit");
  cmd_->add_option("--worst", worst_, "override the spec's worst runs kept per metric");
  cmd_->add_option("--require", require_,
                   "SUCCESS[@CONFIDENCE]: exit 2 unless the runs demonstrate this success "
                   "probability (overrides the spec's require)");
  cmd_->add_flag("--retry-failed", retry_, "rerun the logged runs that failed");
  cmd_->add_flag("--restart", restart_, "delete the folder's run log, kept runs and plots first");
  cmd_->add_flag("--mpi", mpi_, "distribute over MPI ranks (automatic under mpirun)");
  cmd_->add_flag("--no-plots", no_plots_, "skip the gnuplot PNGs");
  cmd_->add_flag("-q,--quiet", quiet_, "no progress output");
  merge_ = cmd_->add_subcommand("merge", "Combine campaign folders (shards) into one");
  merge_->add_option("dirs", merge_dirs_, "campaign folders")->required();
  merge_->add_option("-o,--out", out_, "merged folder")->required();
  merge_->add_flag("--no-plots", no_plots_, "skip the gnuplot PNGs");
  size_ = cmd_->add_subcommand("size", "Runs a zero-failure demonstration needs");
  size_->add_option("success", success_, "success probability to demonstrate (e.g. 0.99)");
  size_->add_option("confidence", confidence_, "confidence (e.g. 0.9)");
  list_ = cmd_->add_subcommand("list", "List the built-in campaigns");
}

int CampaignCommand::Size() const {
  const long n = ZeroFailureRuns(success_, confidence_);
  if (n < 0) {
    std::cerr << "error: campaign size: expected 0 < success < 1 and 0 < confidence < 1\n";
    return 1;
  }
  std::cout << n << " runs without a failure demonstrate a success probability of " << success_
            << " at " << confidence_ << " confidence (n = ceil(ln(1 - C) / ln p))\n";
  return 0;
}

int CampaignCommand::Merge() {
  CampaignOutcome out = MergeCampaigns(merge_dirs_, out_);
  // The shards' spec.yaml carries their `require` (also one given with --require).
  const CampaignSpec spec = LoadCampaignSpec(out_ + "/spec.yaml");
  InstallInterruptHandlers();
  RerunKeptRuns(spec, out_, jobs_, &InterruptFlag(), &out);
  for (const auto& w : WriteCampaignPage(spec, out, out_, !no_plots_))
    std::cout << "warning: " << w << "\n";
  PrintSummary(out.summary, out_);
  return RequirementExitCode(out.summary);
}

int CampaignCommand::RunSpec() {
  if (spec_.empty()) {
    std::cerr
        << "error: campaign: give a campaign file or built-in name (orbitank campaign list)\n";
    return 1;
  }
  std::unique_ptr<MpiSession> mpi;
  if (mpi_ || LaunchedByMpirun()) {
    if (!MpiBuiltIn() && LaunchedByMpirun() && !mpi_) {
      std::cerr << "error: started by mpirun, but this orbitank was built without MPI\n";
      return 1;
    }
    mpi = std::make_unique<MpiSession>();
  }
  const bool writer = mpi == nullptr || mpi->rank() == 0;
  CampaignSpec spec = LoadCampaignSpec(spec_, sets_);
  if (runs_ > 0) spec.runs = runs_;
  if (worst_ >= 0) spec.worst_count = static_cast<int>(worst_);
  if (!require_.empty()) ApplyRequire(require_, &spec);
  if (print_run_ >= 0) {
    if (writer) std::cout << ScenarioToYaml(ResolveRun(spec, PlanRun(spec, print_run_)));
    return 0;
  }
  CampaignOptions opt;
  opt.out_dir = out_.empty() ? "campaign_" + spec.name : out_;
  if (restart_ && writer)
    for (const char* f : {"campaign.json", "spec.yaml", "runs.jsonl", "runs", "plots"})
      std::filesystem::remove_all(std::filesystem::path(opt.out_dir) / f);
  opt.jobs = jobs_;
  opt.shard = ParseShard(shard_);
  opt.retry_failed = retry_;
  opt.mpi = mpi != nullptr;
  opt.interrupt = &InterruptFlag();  // SIGINT and SIGTERM (a batch scheduler's stop) alike
  ProgressPrinter printer(quiet_ || !writer);
  opt.progress = [&](const CampaignProgress& p) { printer(p); };
  InstallInterruptHandlers();
  if (writer && !quiet_)
    std::cerr << "orbitank campaign " << spec.name << ": " << spec.total_runs() << " runs"
              << (opt.shard.count > 1 ? " (shard " + shard_ + ")" : "") << ", output in "
              << opt.out_dir << "/\n";
  if (writer && spec.require.active() &&
      spec.total_runs() < ZeroFailureRuns(spec.require.success, spec.require.confidence))
    std::cerr << "warning: " << spec.total_runs() << " runs cannot demonstrate success "
              << spec.require.success << " at " << spec.require.confidence
              << " confidence even without a failure ("
              << ZeroFailureRuns(spec.require.success, spec.require.confidence)
              << " needed): the requirement will not be met\n";
  CampaignOutcome out = RunCampaign(spec, opt);
  if (!out.writer) return 0;
  for (const auto& w : out.warnings) std::cout << "warning: " << w << "\n";
  for (const auto& w : WriteCampaignPage(spec, out, opt.out_dir, !no_plots_))
    std::cout << "warning: " << w << "\n";
  PrintSummary(out.summary, opt.out_dir);
  if (out.interrupted) {
    std::cout << "Interrupted: the run log is valid; rerun the same command to continue.\n";
    const int code = InterruptExitCode();  // 130 SIGINT, 143 SIGTERM
    return code != 0 ? code : 130;
  }
  if (opt.shard.count > 1) {
    if (out.summary.requirement.active)
      std::cout << "  (one shard: the requirement is judged by `orbitank campaign merge`)\n";
    return kExitOk;
  }
  return RequirementExitCode(out.summary);
}

int CampaignCommand::Run(const std::string&) {
  try {
    if (list_->parsed()) {
      for (const auto& n : BuiltinCampaignNames()) std::cout << n << "\n";
      return 0;
    }
    if (size_->parsed()) return Size();
    if (merge_->parsed()) return Merge();
    return RunSpec();
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
}

}  // namespace orbitank::cli
