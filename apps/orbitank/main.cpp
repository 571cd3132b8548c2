// orbitank command-line tool: run scenarios (default: every built-in one, i.e. Sec. 5 of the paper
// and beyond), validate scenario files, list what is built in. See docs/scenarios.md.
//
//   orbitank run [SCENARIO ...] [--out DIR] [--set key.path=value ...]
//   orbitank check SCENARIO ... [--set ...] [--print]
//   orbitank list
//   orbitank show NAME          (print a built-in scenario file, to copy and edit)
//   orbitank schema             (every scenario key with default and unit, Markdown)
//   orbitank campaign SPEC ...  (Monte Carlo and sweeps; campaign_command.hpp)
//
// Exit codes: 0 all runs completed and met their thresholds (check: all files valid);
// 1 bad input (message names file, line, key and problem); 2 a run failed a threshold or
// diverged; 130 interrupted (Ctrl-C; the logs written so far are valid, truncated CSVs).
#include <CLI/CLI.hpp>

#include <unistd.h>
#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <deque>
#include <filesystem>
#include <functional>
#include <future>
#include <iostream>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "campaign_command.hpp"
#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/version.hpp"
#include "orbitank/report/report.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace {

namespace fs = std::filesystem;
using namespace orbitank;

std::atomic<bool> g_interrupt{false};

extern "C" void OnSigint(int) {
  g_interrupt.store(true);
  std::signal(SIGINT, SIG_DFL);  // a second Ctrl-C ends the process at once
}

std::vector<Scenario> LoadAll(const std::vector<std::string>& args,
                              const std::vector<std::string>& sets) {
  std::vector<Scenario> out;
  const std::vector<std::string> names = args.empty() ? BuiltinScenarioNames() : args;
  for (const auto& a : names) {
    auto v = LoadScenario(a, sets);
    out.insert(out.end(), v.begin(), v.end());
  }
  return out;
}

int CmdList() {
  std::cout << "Built-in scenarios (orbitank run NAME, orbitank show NAME):\n";
  for (const auto& name : BuiltinScenarioNames()) {
    try {
      const auto runs = LoadBuiltinScenario(name);
      std::cout << "  " << name;
      if (!runs.front().figure.empty()) std::cout << "  [" << runs.front().figure << "]";
      std::cout << "\n      " << runs.front().description << "\n";
      if (runs.size() > 1 || !runs.front().variant.empty()) {
        std::cout << "      variants:";
        for (const auto& r : runs) std::cout << " " << r.variant;
        std::cout << "\n";
      }
    } catch (const std::exception& e) {
      std::cout << "  " << name << "  (invalid: " << e.what() << ")\n";
    }
  }
  std::cout << "Built-in models (model.builtin):\n";
  for (const auto& m : BuiltinModelNames())
    std::cout << "  " << m
              << "  (floating base: 800 kg servicer in orbit; model.base: fixed = ground test with "
                 "gravity)\n";
  return 0;
}

int CmdShow(const std::string& name) {
  const auto text = EmbeddedFile("scenarios/" + name + ".yaml");
  if (!text) {
    std::cerr << "orbitank show: no built-in scenario '" << name << "' (see orbitank list)\n";
    return 1;
  }
  std::cout << *text;
  return 0;
}

int CmdCheck(const std::vector<std::string>& files, const std::vector<std::string>& sets,
             bool print) {
  int bad = 0;
  for (const auto& f : files) {
    try {
      const auto runs = LoadScenario(f, sets);
      for (const auto& s : runs) {
        CheckScenario(s);  // against the robot, as run does before its loop
        if (print) std::cout << ScenarioToYaml(s) << "---\n";
      }
      std::cout << f << ": ok (" << runs.size() << (runs.size() == 1 ? " run" : " runs") << ")\n";
    } catch (const std::exception& e) {
      std::cerr << "error: " << e.what() << "\n";
      ++bad;
    }
  }
  return bad == 0 ? 0 : 1;
}

std::string OutDirFor(const Scenario& s, const std::string& root, std::set<std::string>* used) {
  // Several files may use the same name: keep their folders apart (name, name_2, ...).
  for (int i = 1;; ++i) {
    fs::path dir = fs::path(root) / (i == 1 ? s.name : s.name + "_" + std::to_string(i));
    if (!s.variant.empty()) dir /= s.variant;
    if (used->insert(dir.string()).second) return dir.string();
  }
}

/// Progress on one line of the terminal, at most every 0.2 s (none if quiet or not a tty).
std::function<void(const RunProgress&)> ProgressLine(const std::string& label, bool show) {
  if (!show) return {};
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

void PrintRunLine(const RunResult& r, const std::string& label, bool tty) {
  std::fprintf(stderr, "%s%-44s %-11s %5.1f s  %s\n", tty ? "\r\033[K" : "", label.c_str(),
               Verdict(r).c_str(), r.wall_time, MetricsLine(r).c_str());
  if (!r.message.empty())
    std::fprintf(stderr, "    stopped: %s; %s holds the %ld rows up to there\n", r.message.c_str(),
                 r.csv_path.c_str(), r.csv_rows);
}

/// The summary on stdout; returns the exit code.
int PrintSummary(const std::vector<RunResult>& all, const std::string& out,
                 const std::vector<std::string>& warnings, double total) {
  int failed = 0, diverged = 0;
  std::cout << "\nSummary (" << all.size() << " runs, " << total << " s):\n";
  for (const auto& r : all) {
    const bool ok = r.passed();
    if (r.status == RunStatus::kDiverged)
      ++diverged;
    else if (!ok)
      ++failed;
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
  }
  std::cout << "Report: " << (fs::path(out) / "index.html").string() << ", "
            << (fs::path(out) / "report.md").string() << ", "
            << (fs::path(out) / "summary.json").string() << "\n";
  for (const auto& w : warnings) std::cout << "warning: " << w << "\n";
  if (g_interrupt.load()) {
    std::cout << "Interrupted: the report covers the runs so far; the last CSV is truncated.\n";
    return 130;
  }
  return (failed == 0 && diverged == 0) ? 0 : 2;
}

/// Runs the scenarios one after the other into out; each run's plots are drawn while the next
/// one simulates. False on a configuration error (reported).
bool RunAll(const std::vector<Scenario>& scenarios, const std::string& out, bool quiet,
            std::deque<RunResult>* results, std::vector<std::string>* warnings) {
  const bool tty = isatty(fileno(stderr)) != 0;
  std::vector<std::future<std::string>> plot_jobs;
  std::set<std::string> used;
  bool ok = true;
  for (std::size_t i = 0; i < scenarios.size() && !g_interrupt.load() && ok; ++i) {
    const Scenario& s = scenarios[i];
    RunOptions opt;
    opt.out_dir = OutDirFor(s, out, &used);
    opt.interrupt = &g_interrupt;
    const std::string label =
        "[" + std::to_string(i + 1) + "/" + std::to_string(scenarios.size()) + "] " + s.full_name();
    opt.progress = ProgressLine(label, !quiet && tty);
    try {
      results->push_back(RunScenario(s, opt));
      RunResult& r = results->back();  // a deque: stable while the plots are drawn
      plot_jobs.push_back(std::async(std::launch::async, [&r] { return WriteRunPlots(&r); }));
      if (!quiet) PrintRunLine(r, label, tty);
    } catch (const std::exception& e) {
      std::cerr << (tty ? "\r\033[K" : "") << "error: " << s.full_name() << ": " << e.what()
                << "\n";
      ok = false;
    }
  }
  for (auto& job : plot_jobs) {
    const std::string w = job.get();
    if (!w.empty() && std::find(warnings->begin(), warnings->end(), w) == warnings->end())
      warnings->push_back(w);
  }
  return ok;
}

int CmdRun(const std::vector<std::string>& args, const std::string& out,
           const std::vector<std::string>& sets, bool plots, bool quiet,
           const std::string& command) {
  std::vector<Scenario> scenarios;
  try {
    scenarios = LoadAll(args, sets);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  if (!plots)
    for (auto& s : scenarios) s.output.plots = false;
  std::error_code ec;
  fs::create_directories(out, ec);
  if (ec) {
    std::cerr << "error: --out " << out << ": cannot create the folder: " << ec.message() << "\n";
    return 1;
  }
  std::signal(SIGINT, OnSigint);
  const auto wall0 = std::chrono::steady_clock::now();
  const auto since = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  };
  std::deque<RunResult> results;
  std::vector<std::string> warnings;
  std::cerr << "orbitank: " << scenarios.size() << " run(s), output in " << out << "/\n";
  if (!RunAll(scenarios, out, quiet, &results, &warnings)) return 1;
  std::vector<RunResult> all(std::make_move_iterator(results.begin()),
                             std::make_move_iterator(results.end()));
  try {
    WriteReport(all, ReportInfo{out, command, since()}, &warnings);
  } catch (const std::exception& e) {
    std::cerr << "error: writing the report: " << e.what() << "\n";
    return 1;
  }
  return PrintSummary(all, out, warnings, since());
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "orbitank: passivity-based Cartesian impedance control of a free-floating space robot with "
      "elastic joints (Le Tien 2018). Simulates YAML scenarios and writes a report."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("orbitank ") + Version());

  std::vector<std::string> run_args, sets;
  std::string out = "out";
  bool no_plots = false, quiet = false;
  auto* run =
      app.add_subcommand("run", "Run scenarios (default: all built-in ones) and write the report");
  run->add_option("scenarios", run_args,
                  "scenario files or built-in names (none = all built-in scenarios)");
  run->add_option("-o,--out", out, "output folder")->capture_default_str();
  run->add_option("-s,--set", sets,
                  "override a key for every run, e.g. --set duration=2 (repeatable)")
      ->allow_extra_args(false);
  run->add_flag("--no-plots", no_plots, "skip the gnuplot PNGs");
  run->add_flag("-q,--quiet", quiet, "no progress output");

  std::vector<std::string> check_files, check_sets;
  bool print = false;
  auto* check = app.add_subcommand("check", "Validate scenario files without running them");
  check->add_option("scenarios", check_files, "scenario files or built-in names")->required();
  check->add_option("-s,--set", check_sets, "override a key, as for run")->allow_extra_args(false);
  check->add_flag("-p,--print", print, "print the fully resolved scenario(s)");

  app.add_subcommand("list", "List the built-in scenarios and models");
  std::string show_name;
  auto* show = app.add_subcommand("show", "Print a built-in scenario file (to copy and edit)");
  show->add_option("name", show_name, "built-in scenario name")->required();
  app.add_subcommand("schema", "Print every scenario key with type, default and unit (Markdown)");
  orbitank::cli::CampaignCommand campaign(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  }
  std::string command = "orbitank";
  for (int i = 1; i < argc; ++i) command += std::string(" ") + argv[i];
  try {
    if (app.got_subcommand("list")) return CmdList();
    if (app.got_subcommand("show")) return CmdShow(show_name);
    if (app.got_subcommand("schema")) {
      std::cout << ScenarioSchemaMarkdown();
      return 0;
    }
    if (app.got_subcommand("check")) return CmdCheck(check_files, check_sets, print);
    if (app.got_subcommand("run")) return CmdRun(run_args, out, sets, !no_plots, quiet, command);
    if (campaign.parsed()) return campaign.Run(command);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
