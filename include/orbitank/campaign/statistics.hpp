// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The statistics of a campaign (docs/campaigns.md#statistics): intervals on a pass rate, the
// runs a zero-failure demonstration needs, percentiles and distribution-free intervals on them.
#include <vector>

namespace orbitank {

struct Interval {
  double lo = 0.0, hi = 1.0;
  double halfwidth() const { return 0.5 * (hi - lo); }
};

/// z of a two-sided 95 % interval.
constexpr double kZ95 = 1.959963984540054;

/// Wilson score interval of a proportion (successes of n; n = 0: [0, 1]).
Interval WilsonInterval(long successes, long n, double z = kZ95);

/// One-sided Clopper-Pearson lower bound on the success probability at `confidence`: the p
/// at which `successes` or more of n happen with probability 1 - confidence. With no failure
/// it is (1 - confidence)^(1/n).
double SuccessLowerBound(long successes, long n, double confidence);

/// Runs without a failure that demonstrate success probability p at `confidence` (order
/// statistics: n = ceil(ln(1 - C) / ln p), e.g. 230 for 99 % at 90 %).
long ZeroFailureRuns(double success, double confidence);

/// Percentile q in [0, 1] of sorted values (linear between order statistics); NaN if empty.
double Quantile(const std::vector<double>& sorted, double q);

/// Distribution-free interval on the q-quantile from the order statistics of n sorted values
/// (ranks from the normal approximation of the binomial). [-inf, inf] if n is too small.
Interval QuantileInterval(const std::vector<double>& sorted, double q, double z = kZ95);

}  // namespace orbitank
