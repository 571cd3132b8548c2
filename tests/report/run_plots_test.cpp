// The plots say what their titles say: tank plots only with a tank and with epsilon in range,
// paper-figure names only for the scenarios that reproduce the figure, the contact force along
// the contact, labelled storages in the margin overlay, the plots a control engineer asks for
// where the data exist, scripts that redraw where they sit, and an index.html with a viewport
// and a table of contents.
#include <gtest/gtest.h>

#include <unistd.h>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include "orbitank/report/plots.hpp"
#include "orbitank/report/report.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "testing/files.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

std::vector<std::string> Pngs(const RunResult& r) {
  std::vector<std::string> out;
  for (const auto& p : r.plots) out.push_back(fs::path(p).filename().string());
  return out;
}

bool Has(const std::vector<std::string>& v, const std::string& x) {
  return std::find(v.begin(), v.end(), x) != v.end();
}

/// The gnuplot commands of one PNG in a script (from its `set output` to the next).
std::string Section(const std::string& script, const std::string& png) {
  const auto at = script.find("set output '" + png + "'");
  if (at == std::string::npos) return "";
  return script.substr(at, script.find("set output", at + 1) - at);
}

class RunPlots : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!GnuplotAvailable()) GTEST_SKIP() << "gnuplot not installed";
    root_ = fs::temp_directory_path() / ("orbitank_plots_" + std::to_string(getpid()));
    fs::remove_all(root_);
  }
  void TearDown() override { fs::remove_all(root_); }

  RunResult Run(const std::string& what, std::vector<std::string> sets) {
    sets.push_back("thresholds.allow_unexecutable_motion=true");  // shortened runs
    Scenario s = LoadScenario(what, sets).front();
    RunOptions opt;
    opt.out_dir = (root_ / s.name / s.variant).string();
    RunResult r = RunScenario(s, opt);
    EXPECT_EQ(WriteRunPlots(&r), "");
    return r;
  }

  fs::path root_;
};

TEST_F(RunPlots, StepResponseOfThePaper) {
  const RunResult r = Run("step_response/multi_rate", {"duration=0.8"});
  const auto png = Pngs(r);
  for (const char* p :
       {"fig3_step_response.png", "step_normalized.png", "tank_energy.png", "tank_flows.png",
        "generated_energy.png", "stiffness_eigenvalues.png", "energy_balance.png",
        "joint_torques.png", "link_deflection.png", "friction.png", "joint_motion.png",
        "base_attitude.png", "base_translation.png"})
    EXPECT_TRUE(Has(png, p)) << p;
  const std::string gp = testing::ReadText(fs::path(r.out_dir) / "plots.gp");
  // Epsilon is a curve (inside the autoscaled range) and T is drawn from zero.
  const std::string tank = Section(gp, "tank_energy.png");
  EXPECT_NE(tank.find("set yrange [0:*]"), std::string::npos) << tank;
  EXPECT_NE(tank.find("title 'epsilon = 0.1 J (35)'"), std::string::npos) << tank;
  // Its only arrows are the time marks (vertical, over the frame's height).
  std::istringstream lines(tank);
  for (std::string l; std::getline(lines, l);)
    if (l.starts_with("set arrow")) {
      EXPECT_NE(l.find(", graph 0 to "), std::string::npos) << l;
    }
  // The normalized step: the ideal curve of zeta = 0.7 and the 2 % band.
  const std::string step = Section(gp, "step_normalized.png");
  EXPECT_NE(step.find("ideal: zeta = 0.7"), std::string::npos) << step;
  EXPECT_NE(step.find("2 % band (0.98)"), std::string::npos) << step;
  // Torque tracking per joint around the step.
  const std::string tau = Section(gp, "joint_torques.png");
  EXPECT_NE(tau.find("set multiplot layout 4,2"), std::string::npos) << tau;
  EXPECT_NE(tau.find("column(\"tau_d_7\")"), std::string::npos) << tau;
  EXPECT_NE(tau.find("set xrange [0.1:0.8]"), std::string::npos) << tau;  // step at 0.2 s
  EXPECT_NE(Section(gp, "base_translation.png").find("base_p_z"), std::string::npos);
}

TEST_F(RunPlots, NoTankNoFigureNoTankPlots) {
  // interaction extends nothing from the paper's figures and wall_no_tank has no tank.
  const RunResult r = Run("interaction/wall_no_tank", {"duration=0.5"});
  const auto png = Pngs(r);
  EXPECT_FALSE(Has(png, "tank_energy.png"));
  EXPECT_FALSE(Has(png, "tank_flows.png"));
  EXPECT_TRUE(Has(png, "generated_energy.png"));
  EXPECT_TRUE(Has(png, "translation_errors.png"));
  // The desired path is in tcp_position.png; on its own only as the paper's Fig. 4.
  EXPECT_TRUE(Has(png, "tcp_position.png"));
  EXPECT_FALSE(Has(png, "desired_trajectory.png"));
  for (const auto& p : png) EXPECT_FALSE(p.starts_with("fig")) << p;
  const std::string gp = testing::ReadText(fs::path(r.out_dir) / "plots.gp");
  EXPECT_EQ(gp.find("Fig."), std::string::npos);
  EXPECT_NE(Section(gp, "generated_energy.png").find("'against (31), no tank'"), std::string::npos);
  // full_vs_p4 extends point_to_point (Figs. 4, 5) but is not those figures.
  const RunResult p4 = Run("full_vs_p4/p4_law36", {"duration=0.3"});
  for (const auto& p : Pngs(p4)) EXPECT_FALSE(p.starts_with("fig")) << p;
  const RunResult p2p = Run("point_to_point/impedance", {"duration=0.3"});
  EXPECT_TRUE(Has(Pngs(p2p), "fig5_translation_errors.png"));
  EXPECT_TRUE(Has(Pngs(p2p), "fig4_desired_trajectory.png"));
}

/// The PNG colour type (IHDR byte 25): 3 = palette, 2 = RGB.
int PngColourType(const fs::path& png) {
  std::ifstream in(png, std::ios::binary);
  char head[26] = {};
  in.read(head, sizeof head);
  return in ? static_cast<unsigned char>(head[25]) : -1;
}

// The PNGs are quantized to a palette (pngquant; gnuplot's pngcairo writes RGB, a third larger
// in size than what it shows needs), and a log of up to 4000 rows is plotted as it is, without
// the decimated copy plot_data.csv (which doubled the output of a 16 s run).
TEST_F(RunPlots, CompactPlotsWithoutACopyOfTheLog) {
  const RunResult r = Run("step_response/multi_rate", {"duration=0.5", "output.log_rate_hz=4000"});
  ASSERT_EQ(r.csv_rows, 2001);
  EXPECT_FALSE(fs::exists(fs::path(r.out_dir) / "plot_data.csv"));
  const std::string gp = testing::ReadText(fs::path(r.out_dir) / "plots.gp");
  EXPECT_NE(gp.find("'timeseries.csv'"), std::string::npos);
  ASSERT_FALSE(r.plots.empty());
  if (!PngquantAvailable()) GTEST_SKIP() << "pngquant not installed: the PNGs stay RGB";
  for (const auto& p : r.plots) EXPECT_EQ(PngColourType(p), 3) << p;
  // A longer log is still plotted from a decimated copy.
  const RunResult full =
      Run("step_response/multi_rate", {"duration=1.01", "output.log_rate_hz=4000"});
  EXPECT_TRUE(fs::exists(fs::path(full.out_dir) / "plot_data.csv"));
}

// Momentum of robot + target and the principal values of K_c(q)'s blocks (7) are plotted from
// their columns, with titles that say what changes the momentum; fault and event times are
// marked on the time axes (red for the fault), not on the normalized step's shifted axis.
TEST_F(RunPlots, MomentumStiffnessAndTimeMarks) {
  const RunResult step = Run("step_response/multi_rate", {"duration=0.5"});
  const std::string gp = testing::ReadText(fs::path(step.out_dir) / "plots.gp");
  const std::string h = Section(gp, "momentum.png");
  for (const char* c : {"momentum_x", "momentum_z", "angular_momentum_x", "angular_momentum_z"})
    EXPECT_NE(h.find(std::string("column(\"") + c + "\")"), std::string::npos) << c;
  EXPECT_NE(h.find("constant (no external wrench)"), std::string::npos) << h;
  const std::string k = Section(gp, "stiffness_eigenvalues.png");
  for (const char* c : {"Kc_trans_1", "Kc_trans_3", "Kc_rot_1", "Kc_rot_3", "Kc_eig_min"})
    EXPECT_NE(k.find(std::string("column(\"") + c + "\")"), std::string::npos) << c;
  EXPECT_NE(k.find("[N/m]"), std::string::npos);
  EXPECT_NE(k.find("[Nm/rad]"), std::string::npos);
  EXPECT_TRUE(Has(Pngs(step), "momentum.png"));
  // The step's start (trajectory.start 0.2 s) is marked in time plots, not in the shifted one.
  EXPECT_NE(Section(gp, "joint_torques.png").find("set arrow from 0.2, graph 0"),
            std::string::npos);
  EXPECT_EQ(Section(gp, "step_normalized.png").find("\nset arrow from"), std::string::npos);

  const RunResult wall = Run("interaction/wall_tank", {"duration=0.3"});
  EXPECT_NE(Section(testing::ReadText(fs::path(wall.out_dir) / "plots.gp"), "momentum.png")
                .find("changed only by the walls"),
            std::string::npos);

  const RunResult fault = Run("faults/lock3_impedance",
                              {"duration=0.4", "faults=[{kind: lock, joint: 3, start: 0.25}]"});
  const std::string fgp = testing::ReadText(fs::path(fault.out_dir) / "plots.gp");
  const std::string e = Section(fgp, "translation_errors.png");
  EXPECT_NE(e.find("set arrow from 0.25, graph 0 to 0.25, graph 1 nohead back dt 3 lw 1 lc rgb "
                   "'#c0392b'"),
            std::string::npos)
      << e;
  EXPECT_NE(e.find("set label 'fault 0 lock joint 3 on' at 0.25"), std::string::npos) << e;
}

TEST_F(RunPlots, ScriptsRedrawWhereTheySit) {
  const RunResult r = Run("interaction/wall_tank", {"duration=0.3"});
  const fs::path dir = r.out_dir;
  const std::string gp = testing::ReadText(dir / "plots.gp");
  EXPECT_EQ(gp.find(root_.string()), std::string::npos) << "absolute paths in plots.gp";
  EXPECT_EQ(gp.find("'/"), std::string::npos) << "absolute paths in plots.gp";
  fs::remove(dir / "tcp_position.png");
  const std::string cmd = "cd '" + dir.string() + "' && gnuplot plots.gp >/dev/null 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  EXPECT_TRUE(fs::exists(dir / "tcp_position.png"));
}

TEST_F(RunPlots, ComparisonsShowTheContactAndTheirStorages) {
  std::vector<RunResult> runs = {Run("interaction/wall_tank", {"duration=0.3"}),
                                 Run("interaction/wall_no_tank", {"duration=0.3"})};
  std::vector<std::string> warnings;
  WriteReport(runs, ReportInfo{root_.string(), "orbitank run interaction", 1.0}, &warnings);
  const std::string gp = testing::ReadText(root_ / "interaction" / "compare.gp");
  const std::string force = Section(gp, "compare_contact_force.png");
  EXPECT_NE(force.find("column(\"F_ext_fz\")"), std::string::npos) << force;
  EXPECT_NE(force.find("|F_ext|"), std::string::npos) << force;
  const std::string margin = Section(gp, "compare_generated_energy.png");
  EXPECT_NE(margin.find("'wall_tank (V1 (38), tank)'"), std::string::npos) << margin;
  EXPECT_NE(margin.find("'wall_no_tank ((31), no tank)'"), std::string::npos) << margin;
  // Tank energy only of the run that has a tank: a single curve is no comparison.
  EXPECT_EQ(Section(gp, "compare_tank_energy.png"), "");
  EXPECT_EQ(gp.find(root_.string()), std::string::npos) << "absolute paths in compare.gp";

  const std::string html = testing::ReadText(root_ / "index.html");
  EXPECT_NE(html.find("<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">"),
            std::string::npos);
  const auto nav = html.find("<nav id=\"contents\">");
  ASSERT_NE(nav, std::string::npos);
  EXPECT_LT(nav, html.find("<table>"));  // the report opens with its contents
  // Every plot of a run is listed in the contents and has its anchor.
  for (const auto& r : runs)
    for (const auto& p : r.plots) {
      const std::string id = "run-" + r.scenario.full_name() + "-" + fs::path(p).stem().string();
      EXPECT_NE(html.find("href=\"#" + id + "\""), std::string::npos) << id;
      EXPECT_NE(html.find("id=\"" + id + "\""), std::string::npos) << id;
    }
}

}  // namespace
}  // namespace orbitank
