#include "run_command.hpp"

#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <memory>
#include <mutex>
#include <set>

#include "exit_codes.hpp"
#include "interrupt.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/parallel_for.hpp"
#include "orbitank/report/plots.hpp"
#include "orbitank/report/report.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank::cli {
namespace {

namespace fs = std::filesystem;

/// One run of the command: its result, or why it has none.
struct Slot {
  std::string dir, label;
  RunResult result;
  bool ran = false;
  std::string error;               ///< the run could not be set up or its outputs not be written
  bool output_error = false;       ///< error is a refused write (exit 3), else bad input (exit 1)
  std::future<std::string> plots;  ///< drawn while the next run simulates; "" or a warning
};

std::vector<Scenario> LoadAll(const std::vector<std::string>& args,
                              const std::vector<std::string>& sets) {
  std::vector<Scenario> out;
  for (const auto& a : args.empty() ? BuiltinScenarioNames() : args) {
    auto v = LoadScenario(a, sets);
    out.insert(out.end(), v.begin(), v.end());
  }
  for (const auto& s : out) CheckScenario(s);  // against the robot, before any run starts
  return out;
}

std::string OutDirFor(const Scenario& s, const std::string& root, std::set<std::string>* used) {
  // Several files may use the same name: keep their folders apart (name, name_2, ...).
  for (int i = 1;; ++i) {
    fs::path dir = fs::path(root) / (i == 1 ? s.name : s.name + "_" + std::to_string(i));
    if (!s.variant.empty()) dir /= s.variant;
    if (used->insert(dir.string()).second) return dir.string();
  }
}

/// Progress on one line of the terminal, at most every 0.2 s.
std::function<void(const RunProgress&)> ProgressLine(const std::string& label) {
  using Clock = std::chrono::steady_clock;
  auto last = std::make_shared<Clock::time_point>(Clock::now());
  return [label, last](const RunProgress& p) {
    const auto now = Clock::now();
    if (std::chrono::duration<double>(now - *last).count() < 0.2) return;
    *last = now;
    std::fprintf(stderr, "\r%s  t = %6.2f / %.2f s  (%3.0f %%, %.1f s wall)   ", label.c_str(), p.t,
                 p.duration, 100.0 * p.t / p.duration, p.wall);
    std::fflush(stderr);
  };
}

void PrintRunLine(const Slot& slot, bool tty) {
  const char* clear = tty ? "\r\033[K" : "";
  if (!slot.ran) {
    if (!slot.error.empty())
      std::fprintf(stderr, "%serror: %s: %s\n", clear, slot.label.c_str(), slot.error.c_str());
    return;
  }
  const RunResult& r = slot.result;
  std::fprintf(stderr, "%s%-44s %-11s %5.1f s  %s\n", clear, slot.label.c_str(), Verdict(r).c_str(),
               r.wall_time, MetricsLine(r).c_str());
  if (!r.message.empty())
    std::fprintf(stderr, "    stopped: %s; %s holds the %ld rows up to there\n", r.message.c_str(),
                 r.csv_path.c_str(), r.csv_rows);
  if (!slot.error.empty()) std::fprintf(stderr, "    error: %s\n", slot.error.c_str());
}

/// Prints the line of each finished run once every run before it has finished: the output is in
/// the order of the command line whatever the scheduling.
class OrderedPrinter {
 public:
  OrderedPrinter(const std::vector<Slot>& slots, bool show, bool tty)
      : slots_(slots), finished_(slots.size(), false), show_(show), tty_(tty) {}
  void Finished(std::size_t i) {
    const std::lock_guard<std::mutex> lock(mutex_);
    finished_[i] = true;
    for (; next_ < slots_.size() && finished_[next_]; ++next_)
      if (show_ || !slots_[next_].error.empty()) PrintRunLine(slots_[next_], tty_);
  }

 private:
  const std::vector<Slot>& slots_;
  std::vector<bool> finished_;
  std::size_t next_ = 0;
  bool show_, tty_;
  std::mutex mutex_;
};

void RunOne(const Scenario& s, int jobs, bool progress, Slot* slot) {
  RunOptions opt;
  opt.out_dir = slot->dir;
  opt.interrupt = &InterruptFlag();
  if (progress && jobs == 1) opt.progress = ProgressLine(slot->label);
  try {
    slot->result = RunScenario(s, opt);
    slot->ran = true;
    if (!slot->result.output_error.empty()) {  // the CSV or the summary was refused
      slot->error = slot->result.output_error;
      slot->output_error = true;
    }
    RunResult* r = &slot->result;  // stable: the slots are not resized while runs go on
    slot->plots = std::async(std::launch::async, [r] { return WriteRunPlots(r); });
  } catch (const OutputError& e) {
    slot->error = e.what();
    slot->output_error = true;
  } catch (const std::exception& e) {
    slot->error = e.what();
  }
}

/// The summary on stdout (runs that ran, in order); returns the exit code.
int PrintSummary(const std::vector<Slot>& slots, const std::string& out,
                 const std::vector<std::string>& warnings, double total, int code) {
  int failed = 0, ran = 0;
  for (const auto& s : slots) ran += s.ran ? 1 : 0;
  std::cout << "\nSummary (" << ran << " runs, " << total << " s):\n";
  for (const auto& slot : slots) {
    if (!slot.ran) continue;
    const RunResult& r = slot.result;
    const bool ok = r.passed() && slot.error.empty();
    if (!ok) ++failed;
    std::cout << "  " << (ok ? "PASS " : (r.status == RunStatus::kCompleted ? "FAIL " : "STOP "))
              << r.scenario.full_name() << "\n      " << MetricsLine(r) << "\n";
    for (const auto& c : r.checks) {
      if (c.pass) continue;
      std::cout << "      threshold failed: " << c.metric << " = " << c.value << " (limit " << c.op
                << " " << c.limit << ")\n";
    }
    if (r.status != RunStatus::kCompleted)
      std::cout << "      " << ToString(r.status) << ": " << r.message
                << " (CSV truncated, valid)\n";
    if (!slot.error.empty()) std::cout << "      output error: " << slot.error << "\n";
  }
  std::cout << "Report: " << (fs::path(out) / "index.html").string() << ", "
            << (fs::path(out) / "report.md").string() << ", "
            << (fs::path(out) / "summary.json").string() << "\n";
  for (const auto& w : warnings) std::cout << "warning: " << w << "\n";
  if (code != kExitOk) return code;
  if (InterruptExitCode() != 0) {
    std::cout
        << "Interrupted: the report covers the runs so far; their CSVs end with a whole row.\n";
    return InterruptExitCode();
  }
  return failed == 0 ? kExitOk : kExitFailed;
}

/// The report's files of an earlier run into the same folder would claim its results.
bool RemoveStaleReport(const std::string& out) {
  for (const char* f : {"summary.json", "index.html", "report.md"}) {
    std::error_code ec;
    fs::remove(fs::path(out) / f, ec);
    if (ec) {
      std::cerr << "error: " << (fs::path(out) / f).string() << ": cannot remove the earlier "
                << "report: " << ec.message() << "\n";
      return false;
    }
  }
  return true;
}

}  // namespace

RunCommand::RunCommand(CLI::App& app) {
  cmd_ =
      app.add_subcommand("run", "Run scenarios (default: all built-in ones) and write the report");
  cmd_->add_option("scenarios", scenarios_,
                   "scenario files or built-in names, each optionally /VARIANT (none = all "
                   "built-in scenarios)");
  cmd_->add_option("-o,--out", out_, "output folder")->capture_default_str();
  cmd_->add_option("-s,--set", sets_,
                   "override a key for every run, e.g. --set duration=2 (repeatable)")
      ->allow_extra_args(false);
  cmd_->add_option("-j,--jobs", jobs_, "runs at the same time (default: every core)")
      ->check(CLI::PositiveNumber);
  cmd_->add_flag("--no-plots", no_plots_, "skip the gnuplot PNGs");
  cmd_->add_flag("--full-log", full_log_,
                 "log every control tick (default: output.log_rate_hz; 25 Hz in the built-in "
                 "scenarios, 100 Hz in the step responses and in yours)");
  cmd_->add_flag("-q,--quiet", quiet_, "no progress output");
}

int RunCommand::Run(const std::string& command) {
  std::vector<Scenario> scenarios;
  try {
    scenarios = LoadAll(scenarios_, sets_);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  }
  for (auto& s : scenarios) {
    if (no_plots_) s.output.plots = false;
    if (full_log_) s.output.log_rate_hz = s.controller.rate_hz;
  }
  std::error_code ec;
  fs::create_directories(out_, ec);
  if (ec) {
    std::cerr << "error: --out " << out_ << ": cannot create the folder: " << ec.message() << "\n";
    return kExitOutput;
  }
  if (!RemoveStaleReport(out_)) return kExitOutput;
  InstallInterruptHandlers();
  const int jobs = jobs_ > 0 ? jobs_ : HardwareJobs();
  const bool tty = isatty(fileno(stderr)) != 0;
  const auto wall0 = std::chrono::steady_clock::now();
  std::vector<Slot> slots(scenarios.size());
  std::set<std::string> used;
  for (std::size_t i = 0; i < slots.size(); ++i) {
    slots[i].dir = OutDirFor(scenarios[i], out_, &used);
    slots[i].label = "[" + std::to_string(i + 1) + "/" + std::to_string(slots.size()) + "] " +
                     scenarios[i].full_name();
  }
  std::cerr << "orbitank: " << scenarios.size() << " run(s) on "
            << std::min(static_cast<std::size_t>(jobs), slots.size()) << " thread(s), output in "
            << out_ << "/\n";
  OrderedPrinter printer(slots, !quiet_, tty);
  ParallelFor(slots.size(), jobs, [&](std::size_t i) {
    if (!InterruptFlag().load()) RunOne(scenarios[i], jobs, !quiet_ && tty, &slots[i]);
    printer.Finished(i);
  });
  int code = kExitOk;
  std::vector<std::string> warnings;
  std::vector<RunResult> done;
  for (auto& slot : slots) {
    if (slot.plots.valid()) {
      const std::string w = slot.plots.get();
      if (!w.empty() && std::find(warnings.begin(), warnings.end(), w) == warnings.end())
        warnings.push_back(w);
    }
    if (!slot.error.empty())
      code = std::max<int>(code, slot.output_error ? kExitOutput : kExitBadInput);
    if (slot.ran) done.push_back(slot.result);
  }
  const auto since = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  try {
    WriteReport(done, ReportInfo{out_, command, since()}, &warnings);
  } catch (const std::exception& e) {
    std::cerr << "error: writing the report: " << e.what() << "\n";
    code = kExitOutput;
  }
  return PrintSummary(slots, out_, warnings, since(), code);
}

}  // namespace orbitank::cli
