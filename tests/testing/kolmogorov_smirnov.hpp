#pragma once
// Kolmogorov-Smirnov distance of a sample from a CDF (campaign sampling tests). Below
// 1.63 / sqrt(n) at the 1 % level.
#include <algorithm>
#include <cmath>
#include <vector>

namespace orbitank::testing {

template <class F>
double KolmogorovSmirnov(std::vector<double> x, F cdf) {
  std::sort(x.begin(), x.end());
  double d = 0.0;
  const double n = static_cast<double>(x.size());
  for (std::size_t i = 0; i < x.size(); ++i)
    d = std::max({d, std::abs((i + 1) / n - cdf(x[i])), std::abs(i / n - cdf(x[i]))});
  return d;
}

}  // namespace orbitank::testing
