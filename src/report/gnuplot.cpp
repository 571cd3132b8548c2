#include "gnuplot.hpp"

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "orbitank/report/plots.hpp"

namespace orbitank {

namespace fs = std::filesystem;

bool GnuplotAvailable() {
  static const bool ok = std::system("gnuplot --version >/dev/null 2>&1") == 0;
  return ok;
}

bool PngquantAvailable() {
  static const bool ok = std::system("pngquant --version >/dev/null 2>&1") == 0;
  return ok;
}

namespace report {
namespace {

/// A gnuplot string literal.
std::string Quote(const std::string& path) {
  std::string o = "'";
  for (char c : path) o += (c == '\'') ? std::string("''") : std::string(1, c);
  return o + "'";
}

std::string ShellQuote(const std::string& s) {
  std::string o = "'";
  for (char c : s) o += (c == '\'') ? std::string("'\\''") : std::string(1, c);
  return o + "'";
}

std::string Terminal(int width, int height) {
  static const bool cairo = std::system("gnuplot -e 'set terminal pngcairo' >/dev/null 2>&1") == 0;
  const std::string size = " size " + std::to_string(width) + "," + std::to_string(height);
  return cairo ? "pngcairo" + size + " font 'sans,11' noenhanced" : "png" + size + " noenhanced";
}

const char* kHeader =
    "set datafile separator comma\nset grid\nset key outside right top\n"
    "set border lw 1\nset style data lines\n";

std::string Col(const std::string& name, double scale) {
  std::ostringstream o;
  if (scale == 1.0)
    o << "(column(\"" << name << "\"))";
  else
    o << "(column(\"" << name << "\")*" << scale << ")";
  return o.str();
}

/// path as seen from dir (both as given, relative to the current folder or absolute).
std::string RelativeTo(const std::string& path, const std::string& dir) {
  const fs::path rel = fs::absolute(path).lexically_normal().lexically_relative(
      fs::absolute(dir).lexically_normal());
  return rel.empty() ? path : rel.string();
}

/// The time marks as vertical lines over the frame's height, labelled at its top if `labels`
/// (marks outside the frame's x range are not drawn by gnuplot).
void EmitMarks(std::ostream& gp, const std::vector<TimeMark>& marks, bool labels) {
  for (const TimeMark& m : marks) {
    std::ostringstream t;
    t.precision(10);
    t << m.t;
    const char* colour = m.fault ? "'#c0392b'" : "'gray55'";
    const std::string label = m.label.size() > 40 ? m.label.substr(0, 37) + "..." : m.label;
    gp << "set arrow from " << t.str() << ", graph 0 to " << t.str()
       << ", graph 1 nohead back dt 3 lw 1 lc rgb " << colour << "\n";
    if (!labels) continue;
    gp << "set label " << Quote(label) << " at " << t.str()
       << ", graph 0.98 rotate by 90 right offset -0.7,0 font ',8' textcolor rgb " << colour
       << " front\n";
  }
}

/// One frame: title, labels, the plot's own commands and its curves. Settings of the previous
/// frame (ranges, arrows, labels) are reset first.
/// marks: drawn where x is time, labelled unless `panel` is a later panel of a multiplot.
void EmitFrame(std::ostream& gp, const std::string& dir, const PlotSpec& p, bool panel,
               const std::vector<TimeMark>& marks, bool labels = true) {
  gp << "unset arrow\nunset label\nset autoscale\n"
     << (panel ? "set key inside right top opaque\n" : "set key outside right top\n");
  gp << "set title " << Quote(p.title) << "\n";
  gp << "set xlabel " << Quote(p.xlabel) << "\nset ylabel " << Quote(p.ylabel) << "\n";
  for (const ColumnStats& c : p.stats)  // every ::0::0 is the first row after the header
    gp << "stats " << Quote(RelativeTo(c.file, dir)) << " using (" << Column(c.column) << ")"
       << (c.first_row ? " every ::0::0" : "") << " name " << Quote(c.var) << " nooutput\n";
  gp << p.extra;
  if (p.time_axis) EmitMarks(gp, marks, labels);
  gp << "plot ";
  for (std::size_t i = 0; i < p.series.size(); ++i) {
    const Series& s = p.series[i];
    gp << (i ? ", \\\n     " : "") << Quote(RelativeTo(s.file, dir));
    gp << " using " << s.using_ << " with " << s.style << " title " << Quote(s.title);
  }
  gp << "\n";
}

void EmitPlot(std::ostream& gp, const std::string& dir, const PlotSpec& p,
              const std::vector<TimeMark>& marks) {
  const int rows = static_cast<int>((p.panels.size() + 1) / 2);
  gp << "set terminal " << (p.panels.empty() ? Terminal(960, 540) : Terminal(1280, 300 * rows))
     << "\n";
  gp << "set output " << Quote(p.png) << "\n";
  if (p.panels.empty()) {
    EmitFrame(gp, dir, p, false, marks);
    return;
  }
  gp << "set multiplot layout " << rows << ",2 title " << Quote(p.title) << "\n";
  const std::vector<TimeMark> none;  // labels in the first panel only
  for (const PlotSpec& panel : p.panels)
    EmitFrame(gp, dir, panel, true, p.time_axis ? marks : none, &panel == &p.panels.front());
  gp << "unset multiplot\n";
}

/// Runs the script in its folder; returns "" or a warning.
std::string RunGnuplot(const std::string& dir, const std::string& script_path) {
  const std::string log = script_path + ".log";
  const std::string cmd = "cd " + ShellQuote(dir) + " && gnuplot " +
                          ShellQuote(fs::path(script_path).filename().string()) + " >" +
                          ShellQuote(fs::absolute(log).string()) + " 2>&1";
  const int rc = std::system(cmd.c_str());
  if (rc != 0) return "gnuplot failed on " + script_path + " (see " + log + ")";
  std::error_code ec;
  fs::remove(log, ec);
  return "";
}

/// Quantizes the PNGs in dir to a 64-colour palette in place (Debian's pngquant; without it they
/// stay as gnuplot wrote them): a plot has a few line colours and their antialiasing shades, so
/// this keeps what it shows at about a third of the size. A PNG pngquant cannot shrink stays.
void CompactPngs(const std::string& dir, const std::vector<PlotSpec>& plots) {
  if (!PngquantAvailable() || plots.empty()) return;
  std::string cmd = "cd " + ShellQuote(dir);
  cmd.append(" && pngquant --force --skip-if-larger --ext .png --speed 7 64 --");
  for (const auto& p : plots)  // (appended: GCC 12 warns falsely on " " + std::string&&)
    if (fs::exists(fs::path(dir) / p.png)) cmd.append(" ").append(ShellQuote(p.png));
  cmd.append(" >/dev/null 2>&1");
  [[maybe_unused]] const int rc = std::system(cmd.c_str());  // 98/99: kept as they were
}

/// The plots of a long log read a decimated copy of it (about kPlotRows rows): gnuplot parses the
/// file once per curve, which for a full-rate log costs more than the simulation.
constexpr long kPlotRows = 2000;

}  // namespace

std::string TimeSeries(const std::string& y, double scale) {
  return Col("t", 1.0) + ":" + Col(y, scale);
}

std::string TimeExpr(const std::string& expr) { return Col("t", 1.0) + ":(" + expr + ")"; }

std::string Column(const std::string& name) { return "column(\"" + name + "\")"; }

void AddSeries(PlotSpec* plot, const std::string& csv, const std::string& prefix,
               const std::vector<std::string>& suffixes, double scale,
               const std::string& title_prefix) {
  for (const auto& s : suffixes)
    plot->series.push_back({csv, TimeSeries(prefix + s, scale), title_prefix + s});
}

void AddCurves(PlotSpec* plot, const std::string& csv, const std::vector<ColumnCurve>& curves) {
  for (const auto& c : curves) {
    plot->series.push_back({csv, TimeSeries(c.column), c.title});
    if (!c.style.empty()) plot->series.back().style = c.style;
  }
}

std::string RenderPlots(const std::string& dir, const std::string& script_name,
                        const std::vector<PlotSpec>& plots, std::vector<std::string>* pngs,
                        const std::vector<TimeMark>& marks) {
  const std::string script = (fs::path(dir) / script_name).string();
  {
    std::ofstream gp(script);
    if (!gp) return "cannot write " + script;
    gp << "# gnuplot " << script_name << " (in this folder) redraws the plots.\n" << kHeader;
    for (const auto& p : plots) EmitPlot(gp, dir, p, marks);
  }
  const std::string warn = RunGnuplot(dir, script);
  CompactPngs(dir, plots);
  for (const auto& p : plots) {
    const std::string path = (fs::path(dir) / p.png).string();  // from here, not from dir
    if (fs::exists(path)) pngs->push_back(path);
  }
  return warn;
}

namespace {

/// A log of at most 2 kPlotRows rows is plotted as it is (the default 100 Hz log of a run up to
/// 40 s): a copy would add to the output more than it saves gnuplot.
bool NeedsPlotCopy(const RunResult& r) { return r.csv_rows >= 2 * kPlotRows; }

}  // namespace

std::string PlotDataPath(const RunResult& r) {
  return NeedsPlotCopy(r) ? (fs::path(r.out_dir) / "plot_data.csv").string() : r.csv_path;
}

bool WritePlotData(const RunResult& r) {
  if (!NeedsPlotCopy(r)) {  // an earlier, longer run's copy in the same folder goes
    std::error_code ec;
    fs::remove(fs::path(r.out_dir) / "plot_data.csv", ec);
    return true;
  }
  std::ifstream in(r.csv_path);
  std::ofstream out(PlotDataPath(r));
  if (!in || !out) return false;
  const long every = std::max(1L, r.csv_rows / kPlotRows);
  std::string line, last;
  long i = -1;
  while (std::getline(in, line)) {
    if (i < 0 || i % every == 0) out << line << "\n";
    last = (i >= 0 && i % every != 0) ? line : std::string();
    ++i;
  }
  if (!last.empty()) out << last << "\n";
  return static_cast<bool>(out);
}

}  // namespace report
}  // namespace orbitank
