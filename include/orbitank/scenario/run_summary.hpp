// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Text summaries of a run: the summary.json the runner writes, the one-line metrics text of the
// console and the report, and the verdict word.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank {

/// The summary of a run as JSON text (written by hand, no JSON library).
std::string SummaryJson(const RunResult& result);

/// The "passivity" and "status_counts" members of summary.json (each line indented by two
/// spaces, followed by a comma).
std::string VerdictJson(const PassivityMargins& p, const StatusCounts& c);

/// One-line text summary of a run's metrics (for the console).
std::string MetricsLine(const RunResult& r);

/// "PASS", "UNSTABLE (expected)" (thresholds.expect_unstable, instability shown), "FAIL"
/// (completed, a threshold missed), "WRITE ERROR" or the status ("diverged", "interrupted").
std::string Verdict(const RunResult& r);

/// "N runs, P passed, U unstable as expected, F failed" (the U part only if there are some).
std::string VerdictTally(const std::vector<RunResult>& runs);

/// v * scale with precision decimals; "-" if not finite.
std::string FormatFixed(double v, double scale, int precision);

}  // namespace orbitank
