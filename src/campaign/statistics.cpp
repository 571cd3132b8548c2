#include "orbitank/campaign/statistics.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace orbitank {

namespace {

/// log P(X >= k) for X ~ Binomial(n, p), summed in log space (n up to millions).
double LogUpperTail(long k, long n, double p) {
  if (k <= 0) return 0.0;
  if (p <= 0.0) return -HUGE_VAL;
  if (p >= 1.0) return 0.0;
  double best = -HUGE_VAL;
  std::vector<double> terms;
  terms.reserve(static_cast<std::size_t>(n - k + 1));
  for (long i = k; i <= n; ++i) {
    const double t = std::lgamma(n + 1.0) - std::lgamma(i + 1.0) - std::lgamma(n - i + 1.0) +
                     i * std::log(p) + (n - i) * std::log1p(-p);
    terms.push_back(t);
    best = std::max(best, t);
  }
  double sum = 0.0;
  for (const double t : terms) sum += std::exp(t - best);
  return best + std::log(sum);
}

}  // namespace

Interval WilsonInterval(long successes, long n, double z) {
  if (n <= 0) return {0.0, 1.0};
  const double nn = static_cast<double>(n), p = static_cast<double>(successes) / nn;
  const double z2 = z * z, denom = 1.0 + z2 / nn;
  const double centre = (p + z2 / (2.0 * nn)) / denom;
  const double half = z * std::sqrt(p * (1.0 - p) / nn + z2 / (4.0 * nn * nn)) / denom;
  return {std::max(0.0, centre - half), std::min(1.0, centre + half)};
}

double SuccessLowerBound(long successes, long n, double confidence) {
  if (n <= 0 || successes <= 0) return 0.0;
  const double alpha = 1.0 - confidence;
  if (successes == n) return std::pow(alpha, 1.0 / static_cast<double>(n));
  // P(X >= successes | p) grows with p: bisect for the p where it equals alpha.
  double lo = 0.0, hi = 1.0;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    (LogUpperTail(successes, n, mid) < std::log(alpha) ? lo : hi) = mid;
  }
  return lo;
}

long ZeroFailureRuns(double success, double confidence) {
  if (!(success > 0.0 && success < 1.0 && confidence > 0.0 && confidence < 1.0)) return -1;
  // Round the ratio to 12 digits first so that e.g. ln 0.1 / ln 0.9 = 21.85... or an exact
  // integer ratio does not become one more run through the last bit of the logarithms.
  const double n = std::log(1.0 - confidence) / std::log(success);
  return static_cast<long>(std::ceil(n * (1.0 - 1e-12)));
}

double Quantile(const std::vector<double>& sorted, double q) {
  if (sorted.empty()) return std::numeric_limits<double>::quiet_NaN();
  const double pos = q * static_cast<double>(sorted.size() - 1);
  const auto i = static_cast<std::size_t>(std::floor(pos));
  if (i + 1 >= sorted.size()) return sorted.back();
  return sorted[i] + (pos - static_cast<double>(i)) * (sorted[i + 1] - sorted[i]);
}

Interval QuantileInterval(const std::vector<double>& sorted, double q, double z) {
  const double n = static_cast<double>(sorted.size());
  const double sd = std::sqrt(n * q * (1.0 - q));
  const long l = static_cast<long>(std::floor(n * q - z * sd));  // 1-based ranks
  const long u = static_cast<long>(std::ceil(n * q + z * sd)) + 1;
  if (l < 1 || u > static_cast<long>(sorted.size())) return {-HUGE_VAL, HUGE_VAL};
  return {sorted[static_cast<std::size_t>(l - 1)], sorted[static_cast<std::size_t>(u - 1)]};
}

}  // namespace orbitank
