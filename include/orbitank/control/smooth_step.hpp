// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The C^1 ramp every online change of the controller follows (mode blends, gain ramps):
// s(x) = (1 - cos(pi x)) / 2 on [0, 1], flat at both ends, so the changed term starts and ends
// without a kink; its largest slope is pi/2 per unit of x.
#include <algorithm>
#include <cmath>

namespace orbitank {

inline double SmoothStep(double x) {
  x = std::max(0.0, std::min(1.0, x));
  return 0.5 * (1.0 - std::cos(3.14159265358979323846 * x));
}

}  // namespace orbitank
