// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The report of a set of runs, part of the orbitank_report library, not of the core:
//   index.html     every plot and the metrics table
//   report.md      metrics table, pass/fail, and the paper's figures side by side
//   summary.json   all run summaries
// Variants of one scenario get overlay plots (plots.hpp).
#include <string>
#include <vector>

#include "orbitank/report/plots.hpp"
#include "orbitank/scenario/runner.hpp"

namespace orbitank {

struct ReportInfo {
  std::string out_dir;  ///< report root
  std::string command;  ///< the command line that produced it
  double total_wall_time = 0.0;
};

/// index.html, report.md and summary.json in info.out_dir (comparison plots included).
void WriteReport(std::vector<RunResult>& runs, const ReportInfo& info,
                 std::vector<std::string>* warnings);

}  // namespace orbitank
