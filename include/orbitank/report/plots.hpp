// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The plots of runs (gnuplot, PNG), part of the orbitank_report library, not of the core:
//   <run dir>/*.png          per run: TCP position / step response (Fig. 3 where the scenario
//                            reproduces it) and the normalized step against the ideal 2nd-order
//                            curve, desired trajectory (Fig. 4), translation errors (Fig. 5),
//                            orientation error; with a tank its energy, flows and valves;
//                            cumulative generated energy, K_c(q) eigenvalues, the plant's energy
//                            balance; per joint tau against tau_d, motor torques, deflection
//                            theta - q, friction estimate against the true friction, joint
//                            motion; base attitude and translation, contact force
//                            (docs/scenarios.md, "Outputs")
//   <scenario>/compare_*.png variants of one scenario overlaid (e.g. law (27) vs (36))
// If gnuplot is missing the plots are skipped with a warning; a run never fails because of it.
// The scripts (plots.gp, compare.gp) use paths relative to their folder: `gnuplot plots.gp`
// there redraws the PNGs.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank {

/// True if `gnuplot` can be run (checked once).
bool GnuplotAvailable();
/// True if Debian's pngquant is installed: the PNGs are then quantized to a palette (a third of
/// the size).
bool PngquantAvailable();

/// Writes the PNGs of one run next to its CSV and stores their paths in result->plots.
/// Returns "" or a warning (gnuplot missing / failed).
std::string WriteRunPlots(RunResult* result);

/// Overlay plots of the variants of one scenario into dir; returns the PNG paths written.
std::vector<std::string> WriteComparisonPlots(const std::vector<const RunResult*>& variants,
                                              const std::string& dir, std::string* warning);

}  // namespace orbitank
