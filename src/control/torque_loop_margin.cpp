// Delay margin of the torque loop (11) on the two-mass joint; see torque_loop_margin.hpp.
#include "orbitank/control/torque_loop_margin.hpp"

#include <cmath>
#include <complex>

namespace orbitank {

TorqueLoopMargin ComputeTorqueLoopMargin(double K, double B, double I, double k_T, double k_S) {
  constexpr double kTwoPi = 6.283185307179586;
  TorqueLoopMargin m;
  const double a = K / B;
  const double wa2 = (I > 0.0 && std::isfinite(I)) ? a + K / I : a;  // open-loop mode^2
  const double wn2 = wa2 + a * k_T;
  m.frequency_hz = std::sqrt(wn2) / kTwoPi;
  m.zeta = a * k_S / (2.0 * std::sqrt(wn2));
  if (k_T == 0.0 && k_S == 0.0) return m;  // no feedback: nothing to destabilize
  // |w^2 - wa2| = a |k_T + j k_S w|  <=>  x^2 - (2 wa2 + a^2 k_S^2) x + wa2^2 - a^2 k_T^2 = 0.
  const double p = 2.0 * wa2 + a * a * k_S * k_S;
  const double c = wa2 * wa2 - a * a * k_T * k_T;
  const double disc = p * p - 4.0 * c;
  if (disc < 0.0) return m;
  for (const double sign : {1.0, -1.0}) {
    const double x = 0.5 * (p + sign * std::sqrt(disc));
    if (x <= 0.0) continue;
    const double w = std::sqrt(x);
    // (w^2 - wa2) = a (k_T + j k_S w) e^(-j w T_d): the phase lag w T_d closes the gap.
    const double gap = std::arg(std::complex<double>(w * w - wa2, 0.0)) -
                       std::arg(std::complex<double>(k_T, k_S * w));
    const double lag = std::fmod(std::fmod(-gap, kTwoPi) + kTwoPi, kTwoPi);
    if (lag / w < m.delay_margin) {
      m.delay_margin = lag / w;
      m.crossover_hz = w / kTwoPi;
    }
  }
  return m;
}

}  // namespace orbitank
