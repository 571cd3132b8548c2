// The PNGs of one run (run_plot_sets.hpp: tracking, energy, joints, base), with the run's time
// marks (time_marks.hpp) on their time axes, and the overlays of a scenario's variants.
#include <filesystem>

#include "orbitank/common/error.hpp"
#include "orbitank/report/plots.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"
#include "run_plot_sets.hpp"

namespace orbitank {

namespace fs = std::filesystem;
using report::PlotSpec;
using report::TimeSeries;

std::string WriteRunPlots(RunResult* r) {
  r->plots.clear();
  if (r->out_dir.empty() || r->csv_path.empty() || !r->scenario.output.plots) return "";
  if (!GnuplotAvailable()) return "gnuplot not found: plots skipped (install gnuplot-nox)";
  if (r->csv_rows < 2) return "too few samples to plot for " + r->scenario.full_name();
  {  // PNGs of an earlier run into the same folder would be listed as this run's
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(r->out_dir, ec))
      if (e.path().extension() == ".png") fs::remove(e.path(), ec);
  }
  if (!report::WritePlotData(*r)) return "cannot write " + report::PlotDataPath(*r);
  const std::string csv = report::PlotDataPath(*r);
  std::vector<PlotSpec> plots;
  report::AddTrackingPlots(*r, csv, &plots);
  report::AddEnergyPlots(*r, csv, &plots);
  report::AddJointPlots(*r, csv, &plots);
  report::AddBasePlots(*r, csv, &plots);
  std::vector<report::TimeMark> marks;
  try {
    marks = report::TimeMarks(*r, report::ReadLogColumns(csv, report::TimeMarkColumns(),
                                                         report::OptionalTimeMarkColumns()));
  } catch (const ConfigError&) {  // an unreadable log has been reported; plots without marks
  }
  return report::RenderPlots(r->out_dir, "plots.gp", plots, &r->plots, marks);
}

std::vector<std::string> WriteComparisonPlots(const std::vector<const RunResult*>& variants,
                                              const std::string& dir, std::string* warning) {
  std::vector<std::string> out;
  if (variants.size() < 2 || !GnuplotAvailable()) return out;
  bool any_env = false;
  for (const auto* r : variants) {
    if (r->csv_rows < 2) return out;
    any_env |= report::HasEnvironment(r->scenario);
  }
  const std::string name = variants.front()->scenario.name;
  std::vector<PlotSpec> plots;
  // One curve per variant that has the quantity (keep(r)), labelled by label(r).
  auto add = [&](const std::string& png, const std::string& title, const std::string& ylabel,
                 const std::string& using_, auto keep, auto label) {
    PlotSpec p = report::Plot(png, title + " - " + name, ylabel);
    for (const auto* r : variants) {
      if (!keep(*r)) continue;
      const std::string data =
          fs::exists(report::PlotDataPath(*r)) ? report::PlotDataPath(*r) : r->csv_path;
      p.series.push_back({data, using_, label(*r)});
    }
    if (p.series.size() >= 2) plots.push_back(p);
  };
  const auto all = [](const RunResult&) { return true; };
  const auto variant = [](const RunResult& r) { return r.scenario.variant; };
  const auto impedance = [](const RunResult& r) { return ImpedanceMode(r.scenario); };
  const auto tank = [](const RunResult& r) { return ActiveTank(r.scenario) != nullptr; };
  add("compare_position_error.png", "TCP position error |p - p_d|, variants", "[mm]",
      TimeSeries("e_p_norm", report::kMm), all, variant);
  add("compare_orientation_error.png", "TCP orientation error, variants", "[deg]",
      TimeSeries("e_rot_angle", report::kDeg), all, variant);
  add("compare_base_attitude.png", "Base attitude change, variants", "[deg]",
      TimeSeries("base_rot_angle", report::kDeg), all, variant);
  // Runs with and without a tank measure against different storages: say which.
  add("compare_generated_energy.png",
      "Cumulative generated energy against the controller's storage, variants",
      "[J] (a rise: energy generated)", TimeSeries("passivity_margin", -1.0), impedance,
      [](const RunResult& r) {
        return r.scenario.variant +
               (ActiveTank(r.scenario) ? " (V1 (38), tank)" : " ((31), no tank)");
      });
  add("compare_tank_energy.png", "Tank energy T, variants with a tank", "[J]", TimeSeries("tank_T"),
      tank, variant);
  if (any_env)
    add("compare_contact_force.png", "Contact force |F_ext| (force part), variants", "[N]",
        report::TimeExpr(report::ForceNorm()), all, variant);
  const std::string w = report::RenderPlots(dir, "compare.gp", plots, &out);
  if (!w.empty() && warning != nullptr) *warning = w;
  return out;
}

}  // namespace orbitank
