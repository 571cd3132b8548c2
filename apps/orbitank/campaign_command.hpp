#pragma once
// `orbitank campaign`: Monte Carlo campaigns and sweeps (docs/campaigns.md).
#include <CLI/CLI.hpp>

#include <string>

namespace orbitank::cli {

class CampaignCommand {
 public:
  /// Registers the subcommand (and its merge / size / list subcommands) on app.
  explicit CampaignCommand(CLI::App& app);
  bool parsed() const { return cmd_->parsed(); }
  /// Exit code: 0 done, 1 bad input, 2 the spec's `require` not demonstrated, 130 / 143
  /// interrupted (the folder then resumes).
  int Run(const std::string& command_line);

 private:
  int RunSpec();
  int Merge();
  int Size() const;

  CLI::App* cmd_;
  CLI::App *merge_, *size_, *list_;
  std::string spec_, out_, shard_ = "0/1", require_;
  std::vector<std::string> sets_, merge_dirs_;
  long runs_ = 0, print_run_ = -1, worst_ = -1;
  int jobs_ = 0;
  bool retry_ = false, restart_ = false, no_plots_ = false, quiet_ = false, mpi_ = false;
  double success_ = 0.99, confidence_ = 0.9;
};

}  // namespace orbitank::cli
