#include "campaign_plots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>

#include "gnuplot.hpp"
#include "orbitank/common/json_text.hpp"

namespace orbitank::report {

namespace fs = std::filesystem;

namespace {

/// Every plot of the script starts from gnuplot's defaults for what the others set.
const char* kReset =
    "set autoscale xy\nset xtics autofreq\nset ytics autofreq\nset offsets 0, 0, 0, 0\n";

std::vector<double> Finite(const std::vector<RunRow>& rows, const std::string& metric) {
  std::vector<double> x;
  for (const auto& r : rows)
    if (std::isfinite(r.Metric(metric))) x.push_back(r.Metric(metric));
  std::sort(x.begin(), x.end());
  return x;
}

/// Histogram (20 bins) and ECDF of one metric, from data files of their own.
void Distribution(const std::string& metric, const std::vector<double>& x, const fs::path& pd,
                  std::vector<PlotSpec>* plots) {
  const double lo = x.front(), hi = x.back(), w = (hi > lo ? hi - lo : 1.0) / 20.0;
  std::vector<long> count(20, 0);
  for (const double v : x)
    ++count[std::min<std::size_t>(19, static_cast<std::size_t>((v - lo) / w))];
  {
    std::ofstream h(pd / ("hist_" + metric + ".csv"));
    h << "x,count\n";
    for (int b = 0; b < 20; ++b) h << JsonNumber(lo + (b + 0.5) * w, 9) << "," << count[b] << "\n";
    std::ofstream e(pd / ("ecdf_" + metric + ".csv"));
    e << "x,F\n";
    for (std::size_t i = 0; i < x.size(); ++i)
      e << JsonNumber(x[i], 12) << "," << JsonNumber((i + 1.0) / x.size(), 9) << "\n";
  }
  plots->push_back(
      {"hist_" + metric + ".png",
       metric + ": histogram (" + std::to_string(x.size()) + " runs)",
       metric,
       "runs",
       {{(pd / ("hist_" + metric + ".csv")).string(), "1:2", "count", "boxes fill solid 0.5"}},
       std::string(kReset) + "set boxwidth " + JsonNumber(0.9 * w, 6) + "\n",
       {},
       {}});
  plots->push_back({"ecdf_" + metric + ".png",
                    metric + ": empirical CDF",
                    metric,
                    "fraction of runs",
                    {{(pd / ("ecdf_" + metric + ".csv")).string(), "1:2", "ECDF", "steps lw 1.5"}},
                    std::string(kReset) + "set yrange [0:1]\n",
                    {},
                    {}});
}

/// The varied keys whose values are numbers (sensitivity axes).
std::vector<std::string> NumericKeys(const CampaignSpec& spec, const std::vector<RunRow>& rows) {
  std::vector<std::string> keys;
  for (const auto& a : spec.grid) keys.push_back(a.key);
  for (const auto& p : spec.parameters) keys.push_back(p.key);
  std::vector<std::string> out;
  for (const auto& k : keys) {
    const bool numeric =
        !rows.empty() && std::all_of(rows.begin(), rows.end(),
                                     [&](const RunRow& r) { return std::isfinite(r.Param(k)); });
    if (numeric) out.push_back(k);
  }
  return out;
}

/// Pass rate per point of a 2-D grid, as coloured squares.
void GridMap(const CampaignSpec& spec, const std::vector<RunRow>& rows, const fs::path& pd,
             std::vector<PlotSpec>* plots) {
  const GridAxis &ax = spec.grid[0], &ay = spec.grid[1];
  std::map<std::pair<std::size_t, std::size_t>, std::pair<long, long>> cell;
  for (const auto& r : rows) {
    const auto ix = std::find(ax.values.begin(), ax.values.end(), r.ParamText(ax.key));
    const auto iy = std::find(ay.values.begin(), ay.values.end(), r.ParamText(ay.key));
    auto& c = cell[{static_cast<std::size_t>(ix - ax.values.begin()),
                    static_cast<std::size_t>(iy - ay.values.begin())}];
    ++c.second;
    c.first += r.passed ? 1 : 0;
  }
  std::ofstream f(pd / "grid_map.csv");
  f << "i,j,pass_rate\n";
  for (const auto& [ij, c] : cell)
    f << ij.first << "," << ij.second << "," << JsonNumber(double(c.first) / c.second, 6) << "\n";
  std::string tics = std::string(kReset) + "set xtics (";
  for (std::size_t i = 0; i < ax.values.size(); ++i)
    tics += (i ? ", \"" : "\"") + ax.values[i] + "\" " + std::to_string(i);
  tics += ")\nset ytics (";
  for (std::size_t i = 0; i < ay.values.size(); ++i)
    tics += (i ? ", \"" : "\"") + ay.values[i] + "\" " + std::to_string(i);
  tics +=
      ")\nset cbrange [0:1]\nset palette defined (0 '#b00000', 0.5 '#f0c000', 1 '#008000')\n"
      "set offsets 0.5, 0.5, 0.5, 0.5\n";
  plots->push_back(
      {"grid_map.png",
       "pass rate over the grid",
       ax.key,
       ay.key,
       {{(pd / "grid_map.csv").string(), "1:2:3", "pass rate", "points pt 5 ps 6 lc palette"}},
       tics,
       {},
       {}});
}

}  // namespace

std::vector<std::string> WriteCampaignPlots(const CampaignSpec& spec, const CampaignOutcome& out,
                                            const std::string& dir, std::string* warning) {
  std::vector<std::string> pngs;
  const fs::path pd = fs::path(dir) / "plots";
  std::error_code ec;
  fs::create_directories(pd, ec);
  std::vector<PlotSpec> plots;
  std::vector<std::string> metrics = spec.worst_metrics;
  for (const auto& r : spec.rates)
    if (std::find(metrics.begin(), metrics.end(), r.metric) == metrics.end())
      metrics.push_back(r.metric);
  const std::string csv = (fs::path(dir) / "runs.csv").string();
  const auto keys = NumericKeys(spec, out.rows);
  for (const auto& m : metrics) {
    const std::vector<double> x = Finite(out.rows, m);
    if (x.empty()) continue;
    Distribution(m, x, pd, &plots);
    for (const auto& k : keys)
      plots.push_back(
          {"sens_" + m + "_" + k + ".png",
           m + " against " + k,
           k,
           m,
           {{csv, "(column(\"" + k + "\")):(column(\"" + m + "\"))", "runs", "points pt 7 ps 0.6"}},
           "",
           {},
           {}});
  }
  if (spec.grid.size() == 2) GridMap(spec, out.rows, pd, &plots);
  if (plots.empty()) return pngs;
  *warning = RenderPlots(pd.string(), "plots.gp", plots, &pngs);
  return pngs;
}

}  // namespace orbitank::report
