// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The honest part of a run's verdict (docs/scenarios.md, "Verdict"): besides the scenario's own
// thresholds a run fails when the tank could not pay (deficit), T went below epsilon, a joint
// passed its limit or a value became non-finite, unless its thresholds allow it explicitly
// (thresholds.allow_*). Passivity is judged on the worst-interval margin against the true
// energy: every run with an active tank must keep it >= kTrueEnergyMarginTarget unless its
// thresholds set another limit (min_true_energy_margin, from the measured value and its named
// port, docs/results.md); a run that shows a violation on purpose says so with
// max_true_energy_margin. The controller's own V1 margin is checked when its threshold is set.
// A motion that cannot be executed within the run is rejected before it starts
// (motion_check.hpp).
#include <string>
#include <vector>

#include "orbitank/scenario/event_outcome.hpp"
#include "orbitank/scenario/metrics.hpp"
#include "orbitank/scenario/passivity_margin.hpp"
#include "orbitank/scenario/scenario.hpp"
#include "orbitank/scenario/status_counts.hpp"

namespace orbitank {

/// Tolerance of "T >= epsilon" for the discrete bookkeeping of the valve [J].
inline constexpr double kTankEpsilonTolerance = 1e-3;
/// Worst-interval true-energy margin every run with a tank keeps by default (issue 10) [J].
inline constexpr double kTrueEnergyMarginTarget = -0.005;

/// A named port of the true book (passivity_margin.hpp) and the most it may generate over any
/// interval for its work to be credited [J]: a port explains a small residual of a stable loop,
/// it does not license generation (docs/interpretation.md#named-ports).
struct NamedPortBudget {
  const char* check;  ///< the check's name in summary.json
  double budget;      ///< [J]
  double PassivityMargins::*generation;
};
inline constexpr NamedPortBudget kNamedPortBudgets[] = {
    {"torque_loop_generation", 0.05, &PassivityMargins::generation_loop},
    {"base_reaction_generation", 1.0, &PassivityMargins::generation_base},
    {"nullspace_generation", 0.05, &PassivityMargins::generation_nullspace},
};
/// The margin the verdict judges (check true_energy_with_ports), also in campaigns: the true book
/// with the named ports if every port stayed within its budget, else the true book alone (a port
/// beyond its budget explains nothing; if the true book then misses the limit, a check named
/// after the port fails the run too). NaN in position mode.
double JudgedTrueEnergyMargin(const PassivityMargins& p);

/// Appends the verdict's checks (names as in summary.json) to *checks.
void AppendVerdictChecks(const Scenario& s, const PassivityMargins& p, const StatusCounts& c,
                         const Metrics& m, std::vector<Check>* checks);
/// The checks of thresholds.max_event_torque_jump / max_event_tcp_jump: the worst applied
/// event (an event the run did not reach fails them).
void AppendEventChecks(const ThresholdConfig& th, const std::vector<EventOutcome>& events,
                       std::vector<Check>* checks);

}  // namespace orbitank
