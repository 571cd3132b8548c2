#pragma once
// Plots (gnuplot, PNG) and the report of a set of runs:
//   <run dir>/*.png          per run: TCP position / step response (Fig. 3), desired trajectory
//                            (Fig. 4), translation errors (Fig. 5), orientation error, tank energy,
//                            passivity margin, base attitude, joint and motor torques, contact force
//   <scenario>/compare_*.png variants of one scenario overlaid (e.g. law (27) vs (36))
//   index.html               every plot and the metrics table
//   report.md                metrics table, pass/fail, and the paper's figures side by side
//   summary.json             all run summaries
// If gnuplot is missing the plots are skipped with a warning; the run never fails because of it.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank {

/// True if `gnuplot` can be run (checked once).
bool GnuplotAvailable();

/// Writes the PNGs of one run next to its CSV and stores their paths in result->plots.
/// Returns "" or a warning (gnuplot missing / failed).
std::string WriteRunPlots(RunResult* result);

/// Overlay plots of the variants of one scenario into dir; returns the PNG paths written.
std::vector<std::string> WriteComparisonPlots(const std::vector<const RunResult*>& variants,
                                              const std::string& dir, std::string* warning);

struct ReportInfo {
  std::string out_dir;       ///< report root
  std::string command;       ///< the command line that produced it
  double total_wall_time = 0.0;
};

/// index.html, report.md and summary.json in info.out_dir (comparison plots included).
void WriteReport(std::vector<RunResult>& runs, const ReportInfo& info, std::vector<std::string>* warnings);

/// One-line text summary of a run's metrics (for the console).
std::string MetricsLine(const RunResult& r);

}  // namespace orbitank
