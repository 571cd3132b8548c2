#pragma once
// `orbitank run`: loads and checks the scenarios, runs them on --jobs threads (default: every
// core; each run into its own folder, results by index, so --jobs changes nothing but the wall
// time), writes the report and prints the summary in the order of the command line.
#include <CLI/CLI.hpp>

#include <string>
#include <vector>

namespace orbitank::cli {

class RunCommand {
 public:
  /// Registers the subcommand on app.
  explicit RunCommand(CLI::App& app);
  bool parsed() const { return cmd_->parsed(); }
  /// The exit code (exit_codes.hpp).
  int Run(const std::string& command_line);

 private:
  CLI::App* cmd_;
  std::vector<std::string> scenarios_, sets_;
  std::string out_ = "out";
  bool no_plots_ = false, full_log_ = false, quiet_ = false;
  int jobs_ = 0;  ///< 0: every core
};

}  // namespace orbitank::cli
