// orbitank command-line tool: run scenarios (default: every built-in one, i.e. Sec. 5 of the paper
// and beyond), validate scenario files, list what is built in. See docs/scenarios.md.
//
//   orbitank run [SCENARIO[/VARIANT] ...] [--out DIR] [--set key.path=value ...] [--jobs N]
//                               (run_command.hpp)
//   orbitank check SCENARIO ... [--set ...] [--print]
//   orbitank list
//   orbitank show NAME          (print a built-in scenario file, to copy and edit)
//   orbitank schema             (every scenario key with default and unit, Markdown)
//   orbitank campaign SPEC ...  (Monte Carlo and sweeps; campaign_command.hpp)
//
// Exit codes: exit_codes.hpp (also in orbitank --help).
#include <CLI/CLI.hpp>

#include <iostream>
#include <string>
#include <vector>

#include "campaign_command.hpp"
#include "exit_codes.hpp"
#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/version.hpp"
#include "orbitank/report/report.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using namespace orbitank;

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

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "orbitank: passivity-based Cartesian impedance control of a free-floating space robot with "
      "elastic joints (Le Tien 2018). Simulates YAML scenarios and writes a report."};
  app.require_subcommand(1);
  app.set_version_flag("--version", std::string("orbitank ") + Version());
  app.footer(orbitank::cli::kExitCodeHelp);

  orbitank::cli::RunCommand run(app);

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
    // --help and --version exit 0; every usage error exits 1 (CLI11's own codes are 100+).
    const int rc = app.exit(e);
    return rc == 0 ? 0 : orbitank::cli::kExitBadInput;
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
    if (run.parsed()) return run.Run(command);
    if (campaign.parsed()) return campaign.Run(command);
  } catch (const std::exception& e) {
    std::cerr << "error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
