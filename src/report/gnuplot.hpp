#pragma once
// Internal to the report library: gnuplot plot descriptions and the one place that runs gnuplot.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"
#include "time_marks.hpp"

namespace orbitank::report {

struct Series {
  std::string file;    ///< CSV
  std::string using_;  ///< gnuplot using expression
  std::string title;
  std::string style = "lines lw 1.5";
};

/// Statistics of a CSV column in the gnuplot variables <var>_min, <var>_max: of the first row
/// only (a start value, to plot a change from the start) or of all rows.
struct ColumnStats {
  std::string file, column, var;
  bool first_row = true;
};

struct PlotSpec {
  std::string png;  ///< file name
  std::string title, xlabel = "time [s]", ylabel;
  std::vector<Series> series;
  std::string extra;  ///< extra gnuplot commands (e.g. a range); each plot starts from defaults
  std::vector<ColumnStats> stats;  ///< computed before the curves are drawn
  /// Non-empty: one PNG of these panels (two columns; png and title from this spec, its series
  /// are not drawn).
  std::vector<PlotSpec> panels;
  bool time_axis = true;  ///< x is the run's time: the time marks are drawn (RenderPlots)
};

/// gnuplot using expression "t : scale * column(y)".
std::string TimeSeries(const std::string& y, double scale = 1.0);
/// gnuplot using expression "t : (expr)", expr in terms of Column(...).
std::string TimeExpr(const std::string& expr);
/// The gnuplot value of a CSV column, column("name").
std::string Column(const std::string& name);

/// One series per suffix: column "<prefix><suffix>", titled "<title_prefix><suffix>".
void AddSeries(PlotSpec* plot, const std::string& csv, const std::string& prefix,
               const std::vector<std::string>& suffixes, double scale,
               const std::string& title_prefix);

/// A curve of one CSV column over time: the column, its title, its style ("" = Series' default).
struct ColumnCurve {
  std::string column, title, style = {};
};
/// One series TimeSeries(column) of csv per curve.
void AddCurves(PlotSpec* plot, const std::string& csv, const std::vector<ColumnCurve>& curves);

/// Writes the plots as one gnuplot script dir/script_name, runs it in dir and appends the PNGs
/// that exist afterwards to *pngs. Returns "" or a warning. Every path in the script is relative
/// to dir, so `cd dir && gnuplot script_name` redraws the plots where they sit.
/// marks: vertical lines (red for faults) with their labels on every frame whose x is the
/// run's time.
std::string RenderPlots(const std::string& dir, const std::string& script_name,
                        const std::vector<PlotSpec>& plots, std::vector<std::string>* pngs,
                        const std::vector<TimeMark>& marks = {});

/// What the plots read: the log itself, or for a long log its decimated copy plot_data.csv.
std::string PlotDataPath(const RunResult& r);
/// Writes the copy where one is needed; false if the log cannot be read or the copy written.
bool WritePlotData(const RunResult& r);

}  // namespace orbitank::report
