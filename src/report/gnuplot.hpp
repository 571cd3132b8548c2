#pragma once
// Internal to the report library: gnuplot plot descriptions and the one place that runs gnuplot.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank::report {

struct Series {
  std::string file;    ///< CSV
  std::string using_;  ///< gnuplot using expression
  std::string title;
  std::string style = "lines lw 1.5";
};

struct PlotSpec {
  std::string png;  ///< file name
  std::string title, xlabel = "time [s]", ylabel;
  std::vector<Series> series;
  std::string extra;  ///< extra gnuplot commands (e.g. a horizontal line)
};

/// gnuplot using expression "t : scale * column(y)".
std::string TimeSeries(const std::string& y, double scale = 1.0);

/// One series per suffix: column "<prefix><suffix>", titled "<title_prefix><suffix>".
void AddSeries(PlotSpec* plot, const std::string& csv, const std::string& prefix,
               const std::vector<std::string>& suffixes, double scale,
               const std::string& title_prefix);

/// Writes the plots as one gnuplot script dir/script_name, runs it and appends the PNGs that
/// exist afterwards to *pngs. Returns "" or a warning.
std::string RenderPlots(const std::string& dir, const std::string& script_name,
                        const std::vector<PlotSpec>& plots, std::vector<std::string>* pngs);

/// The decimated copy of a run's log the plots read (next to its CSV).
std::string PlotDataPath(const RunResult& r);
/// Writes it; false if the log cannot be read or the copy written.
bool WritePlotData(const RunResult& r);

}  // namespace orbitank::report
