// The campaign statistics against values worked out independently (published tables, the
// defining property of each bound).
#include "orbitank/campaign/statistics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace orbitank {
namespace {

/// P(X >= k), X ~ Binomial(n, p), summed directly (small n).
double UpperTail(int k, int n, double p) {
  double s = 0.0;
  for (int i = k; i <= n; ++i)
    s += std::exp(std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0)) *
         std::pow(p, i) * std::pow(1.0 - p, n - i);
  return s;
}

TEST(Statistics, ZeroFailureSizing) {
  EXPECT_EQ(ZeroFailureRuns(0.99, 0.90), 230);  // the example
  EXPECT_EQ(ZeroFailureRuns(0.95, 0.95), 59);   // the classic "59 runs"
  EXPECT_EQ(ZeroFailureRuns(0.90, 0.90), 22);
  EXPECT_EQ(ZeroFailureRuns(0.99, 0.95), 299);
  EXPECT_EQ(ZeroFailureRuns(1.0, 0.9), -1);
  // The n found is the first that demonstrates it: n - 1 runs do not.
  EXPECT_GE(SuccessLowerBound(230, 230, 0.90), 0.99);
  EXPECT_LT(SuccessLowerBound(229, 229, 0.90), 0.99);
}

TEST(Statistics, WilsonIntervalMatchesTheTextbook) {
  // 8 of 10: Wilson's formula by hand, centre 0.7168, half-width 0.2266.
  const Interval w = WilsonInterval(8, 10);
  EXPECT_NEAR(w.lo, 0.4902, 1e-4);
  EXPECT_NEAR(w.hi, 0.9434, 1e-4);
  const Interval all = WilsonInterval(10, 10);
  EXPECT_DOUBLE_EQ(all.hi, 1.0);
  EXPECT_NEAR(all.lo, 0.7225, 5e-5);
}

TEST(Statistics, ClopperPearsonLowerBoundHasItsDefiningProperty) {
  for (const auto& [x, n] : {std::pair{19, 20}, std::pair{45, 50}, std::pair{3, 10}}) {
    const double p = SuccessLowerBound(x, n, 0.95);
    EXPECT_NEAR(UpperTail(x, n, p), 0.05, 1e-9) << x << "/" << n;
  }
  // 19 of 20 at 95 %: p^20 + 20 p^19 (1 - p) = 0.05 at p = 0.7839 (worked by hand).
  EXPECT_NEAR(SuccessLowerBound(19, 20, 0.95), 0.7839, 1e-4);
  EXPECT_NEAR(SuccessLowerBound(10, 10, 0.9), std::pow(0.1, 0.1), 1e-15);
}

TEST(Statistics, QuantilesAndTheirOrderStatisticInterval) {
  std::vector<double> x;
  for (int i = 1; i <= 100; ++i) x.push_back(i);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(Quantile(x, 1.0), 100.0);
  EXPECT_DOUBLE_EQ(Quantile(x, 0.5), 50.5);
  // The median of 100 values: the 40th and the 61st order statistics (95 %).
  const Interval m = QuantileInterval(x, 0.5);
  EXPECT_EQ(m.lo, 40.0);
  EXPECT_EQ(m.hi, 61.0);
  // Too few values for a 95 % interval on the 99th percentile.
  EXPECT_TRUE(std::isinf(QuantileInterval(x, 0.99).hi));
}

}  // namespace
}  // namespace orbitank
