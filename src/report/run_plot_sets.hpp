#pragma once
// Internal to the report library: the groups of PNGs of one run, each drawn only where its data
// exist (run_plots.cpp collects them). Names and titles cite the paper's figures only for a
// scenario that reproduces them (its `figure` key).
#include <string>
#include <vector>

#include "gnuplot.hpp"

namespace orbitank::report {

constexpr double kMm = 1000.0, kDeg = 57.29577951308232;

/// True if the scenario's `figure` names the paper's Fig. `number` ("Fig. 3", "Figs. 4, 5").
bool Reproduces(const Scenario& s, int number);

/// A plot with its file name, title and y label.
PlotSpec Plot(const std::string& png, const std::string& title, const std::string& ylabel);

/// " - <scenario/variant>", appended to every title.
std::string Tag(const Scenario& s);

/// "1" .. "n".
std::vector<std::string> JointSuffixes(int n);

/// TCP position (Fig. 3 for a step), the normalized step against the ideal second-order curve,
/// the desired trajectory (Fig. 4), translation (Fig. 5) and orientation errors.
void AddTrackingPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots);
/// Tank energy, flows and valves (with a tank), the cumulative generated energy (39), K_c(q)
/// eigenvalues, the plant's energy balance.
void AddEnergyPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots);
/// Per joint: torque tau against tau_d, motor torques, link deflection theta - q, friction
/// estimate against the true friction, joint motion.
void AddJointPlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots);
/// True if the scenario has contacts or scripted wrenches.
bool HasEnvironment(const Scenario& s);
/// |F_ext| (force part) as a gnuplot expression.
std::string ForceNorm();
/// Base attitude and translation, the external wrench.
void AddBasePlots(const RunResult& r, const std::string& csv, std::vector<PlotSpec>* plots);

}  // namespace orbitank::report
