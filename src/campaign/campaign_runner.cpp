#include "orbitank/campaign/campaign_runner.hpp"

#include <sys/resource.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <mutex>
#include <optional>
#include <sstream>

#include "orbitank/campaign/mpi_driver.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/json_text.hpp"
#include "orbitank/common/parallel_for.hpp"

namespace orbitank {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

/// The early-stop rule on the first n runs (all present): the reason, or "" to go on.
std::string StopReason(const StopRule& rule, const std::map<long, RunRow>& rows, long n) {
  long runs = 0, passed = 0;
  std::vector<double> x;
  for (auto it = rows.begin(); it != rows.end() && it->first < n; ++it) {
    if (it->second.status == "error") continue;
    ++runs;
    passed += it->second.passed ? 1 : 0;
    if (!rule.metric.empty()) {
      const double v = it->second.Metric(rule.metric);
      if (std::isfinite(v)) x.push_back(v);
    }
  }
  std::ostringstream o;
  if (rule.pass_rate_halfwidth > 0.0) {
    const Interval ci = WilsonInterval(passed, runs);
    if (ci.halfwidth() > rule.pass_rate_halfwidth) return "";
    o << "pass-rate 95 % interval [" << JsonNumber(ci.lo, 4) << ", " << JsonNumber(ci.hi, 4)
      << "] within +-" << rule.pass_rate_halfwidth << " after " << n << " runs";
  }
  if (!rule.metric.empty()) {
    std::sort(x.begin(), x.end());
    const Interval ci = QuantileInterval(x, rule.percentile);
    if (!(ci.halfwidth() <= rule.metric_halfwidth)) return "";
    o << (o.tellp() > 0 ? "; " : "") << rule.metric << " p" << 100.0 * rule.percentile
      << " 95 % interval [" << JsonNumber(ci.lo, 4) << ", " << JsonNumber(ci.hi, 4) << "] within +-"
      << rule.metric_halfwidth << " after " << n << " runs";
  }
  return o.str();
}

/// The state of one session shared by the workers: the queue, the log, the stop rule.
class Session {
 public:
  Session(const CampaignSpec& spec, const CampaignOptions& opt, CampaignLog* log)
      : spec_(spec), opt_(opt), log_(log), stop_at_(spec.total_runs()) {
    for (long i = 0; i < spec.total_runs(); ++i) {
      if (!opt.shard.Owns(i)) continue;
      ++share_;
      const auto it = log->rows().find(i);
      if (it == log->rows().end() || (opt.retry_failed && !it->second.passed)) todo_.push_back(i);
      if (it != log->rows().end()) Count(it->second, +1);
    }
    checkpoint_ = spec.stop.min_runs;
    std::lock_guard<std::mutex> lock(mu_);
    CheckStop();
  }

  std::optional<long> Next() {
    std::lock_guard<std::mutex> lock(mu_);
    if (stopped_ || pos_ >= todo_.size() || Interrupted()) return std::nullopt;
    return todo_[pos_++];
  }

  void OnRow(const RunRow& row) {
    std::lock_guard<std::mutex> lock(mu_);
    if (row.status == "interrupted") return;  // not finished: the rerun does it again
    const auto old = log_->rows().find(row.index);
    if (old != log_->rows().end()) Count(old->second, -1);  // a retried run
    log_->Append(row);
    Count(row, +1);
    ++executed_;
    CheckStop();
    if (opt_.progress) opt_.progress(Progress());
  }

  CampaignProgress Progress() const {
    CampaignProgress p;
    p.total = share_;
    p.done = done_;
    p.failed = failed_;
    p.executed = executed_;
    p.wall = std::chrono::duration<double>(Clock::now() - t0_).count();
    return p;
  }

  bool Interrupted() const { return opt_.interrupt != nullptr && opt_.interrupt->load(); }
  long stop_at() const { return stop_at_; }
  long executed() const { return executed_; }
  const std::string& reason() const { return reason_; }
  double wall() const { return std::chrono::duration<double>(Clock::now() - t0_).count(); }

 private:
  /// Keeps the progress counts without a pass over the log per row (10,000 runs).
  void Count(const RunRow& r, int sign) {
    done_ += sign;
    failed_ += r.passed ? 0 : sign;
  }

  /// Evaluated at n = min_runs, min_runs + every, ... once the first n runs are all logged:
  /// the same n whatever the scheduling (sharded campaigns run to the end).
  void CheckStop() {
    if (!spec_.stop.active() || opt_.shard.count > 1) return;
    while (prefix_ < spec_.total_runs() && log_->rows().count(prefix_)) ++prefix_;
    while (!stopped_ && checkpoint_ < spec_.total_runs()) {
      if (prefix_ < checkpoint_) return;
      reason_ = StopReason(spec_.stop, log_->rows(), checkpoint_);
      if (!reason_.empty()) {
        stopped_ = true;
        stop_at_ = checkpoint_;
        return;
      }
      checkpoint_ += spec_.stop.every;
    }
  }

  const CampaignSpec& spec_;
  const CampaignOptions& opt_;
  CampaignLog* log_;
  std::mutex mu_;
  std::vector<long> todo_;
  std::size_t pos_ = 0;
  long share_ = 0, executed_ = 0, checkpoint_ = 0, stop_at_, done_ = 0, failed_ = 0;
  long prefix_ = 0;  ///< the first runs 0..prefix_-1 are all logged
  bool stopped_ = false;
  std::string reason_;
  Clock::time_point t0_ = Clock::now();
};

bool SameResults(const RunRow& a, const RunRow& b) {
  if (a.status != b.status || a.passed != b.passed || a.metrics.size() != b.metrics.size())
    return false;
  for (std::size_t i = 0; i < a.metrics.size(); ++i) {
    const double x = a.metrics[i].second, y = b.metrics[i].second;
    if (!(x == y || (std::isnan(x) && std::isnan(y)))) return false;
  }
  return true;
}

/// Peak resident memory of this process [MB].
double MaxRssMb() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_maxrss) / 1024.0;  // kB on Linux
}

void WriteTiming(const CampaignOptions& opt, const CampaignOutcome& out, int ranks) {
  std::ostringstream o;
  o << "{\"executed\": " << out.executed << ", \"wall_time\": " << JsonNumber(out.wall, 6)
    << ", \"runs_per_second\": "
    << JsonNumber(out.wall > 0 ? static_cast<double>(out.executed) / out.wall : 0.0, 6)
    << ", \"jobs\": " << (opt.jobs > 0 ? opt.jobs : (opt.mpi ? 1 : HardwareJobs()))
    << ", \"mpi_ranks\": " << ranks << ", \"max_rss_mb\": " << JsonNumber(MaxRssMb(), 4) << "}\n";
  WriteFileAtomic((fs::path(opt.out_dir) / "timing.json").string(), o.str());
}

}  // namespace

RunRow ExecuteRun(const CampaignSpec& spec, long index, const std::string& out_dir,
                  const std::atomic<bool>* interrupt, RunResult* result) {
  const auto t0 = Clock::now();
  const RunPlan plan = PlanRun(spec, index);
  RunRow row;
  row.index = index;
  row.id = plan.id;
  row.seed = plan.seed;
  row.params = plan.params;
  try {
    const Scenario s = ResolveRun(spec, plan);
    RunOptions o;
    o.out_dir = out_dir;
    o.interrupt = interrupt;
    RunResult r = RunScenario(s, o);
    row.status = ToString(r.status);
    row.passed = r.passed();
    row.message = r.message;
    for (const auto& c : r.checks)
      if (!c.pass) row.failed_checks.push_back(c.metric);
    row.metrics = CampaignMetrics(r);
    row.applied = r.applied;
    if (result != nullptr) *result = std::move(r);
  } catch (const std::exception& e) {
    row.status = "error";
    row.message = e.what();
  }
  row.wall_time = std::chrono::duration<double>(Clock::now() - t0).count();
  return row;
}

void RerunKeptRuns(const CampaignSpec& spec, const std::string& dir, int jobs,
                   const std::atomic<bool>* interrupt, CampaignOutcome* out) {
  const std::vector<long>& kept = out->summary.kept;
  out->kept.assign(kept.size(), RunResult());
  std::vector<RunRow> again(kept.size());
  ParallelFor(kept.size(), jobs > 0 ? jobs : HardwareJobs(), [&](std::size_t k) {
    const std::string run_dir = (fs::path(dir) / "runs" / RunId(kept[k])).string();
    again[k] = ExecuteRun(spec, kept[k], run_dir, interrupt, &out->kept[k]);
  });
  for (std::size_t k = 0; k < kept.size(); ++k) {
    const auto it = std::find_if(out->rows.begin(), out->rows.end(),
                                 [&](const RunRow& r) { return r.index == kept[k]; });
    if (it != out->rows.end() && !SameResults(*it, again[k]))
      out->warnings.push_back(RunId(kept[k]) +
                              ": the rerun with time series differs from the "
                              "logged run (not reproducible)");
  }
}

void WriteCampaignTables(const CampaignSpec& spec, const std::vector<RunRow>& rows,
                         const CampaignSummary& summary, const std::string& dir) {
  std::string csv = CsvHeader(spec);
  for (const auto& r : rows) csv += CsvLine(spec, r);
  WriteFileAtomic((fs::path(dir) / "runs.csv").string(), csv);
  WriteFileAtomic((fs::path(dir) / "summary.json").string(), CampaignSummaryJson(summary));
  WriteFileAtomic((fs::path(dir) / "summary.md").string(), CampaignSummaryMarkdown(spec, summary));
}

CampaignOutcome RunCampaign(const CampaignSpec& spec, const CampaignOptions& opt) {
  const RunFunction run = [&](long i) { return ExecuteRun(spec, i, "", opt.interrupt); };
  CampaignOutcome out;
  const MpiSession* mpi = opt.mpi ? MpiSession::Current() : nullptr;
  ORBITANK_THROW_UNLESS(!opt.mpi || mpi != nullptr, "campaign: MPI requested without a session");
  if (mpi != nullptr && mpi->rank() > 0) {
    MpiWork(run);
    out.writer = false;
    return out;
  }
  CampaignLog log(opt.out_dir, spec, opt.shard);
  Session session(spec, opt, &log);
  const NextFunction next = [&] { return session.Next(); };
  const RowFunction on_row = [&](const RunRow& r) { session.OnRow(r); };
  if (mpi != nullptr)
    MpiServe(next, opt.jobs > 0 ? opt.jobs : 1, run, on_row);
  else
    ServeThreads(next, opt.jobs, run, on_row);
  out.wall = session.wall();
  out.executed = session.executed();
  out.interrupted = session.Interrupted();
  long planned = 0;
  for (long i = 0; i < session.stop_at(); ++i) planned += opt.shard.Owns(i) ? 1 : 0;
  for (const auto& [i, r] : log.rows())
    if (opt.shard.Owns(i) && i < session.stop_at()) out.rows.push_back(r);
  out.summary = Summarize(spec, out.rows, planned);
  out.summary.stop_reason = session.reason();
  if (!out.interrupted) out.summary.kept = KeptRuns(spec, out.summary, out.rows);
  RerunKeptRuns(spec, opt.out_dir, opt.jobs, opt.interrupt, &out);
  WriteCampaignTables(spec, out.rows, out.summary, opt.out_dir);
  WriteTiming(opt, out, mpi != nullptr ? mpi->size() : 1);
  return out;
}

}  // namespace orbitank
