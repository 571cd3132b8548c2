// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Delay margin of the joint torque loop (11) on the two-mass joint (1)-(3), for choosing gains
// (docs/controllers.md, "Delay margins"). One joint, motor inertia B, stiffness K, link inertia
// I (the link side moving freely; I = infinity is the blocked link), no friction:
//
//   B theta_dd + tau = u,  I q_dd = tau,  tau = K (theta - q)
//   u = k_T (tau_d - tau_m) - k_S tau_m_dot + tau_d,   tau_m(t) = tau(t - T_d)     (11), delayed
//   => tau_dd + K (1/B + 1/I) tau = (K/B) u,   loop L(s) = (K/B)(k_T + k_S s) e^(-s T_d) /
//      (s^2 + K (1/B + 1/I))
//
// The margin is the smallest delay T_d that puts a closed-loop root on the imaginary axis:
// |L(j w)| = 1 gives w (a quadratic in w^2), the phase gives T_d. A zero-order hold at the
// control period adds about half a period, so the margin in whole ticks of measurement delay
// is (T_d - T_s/2) / T_s.
#include <limits>

namespace orbitank {

struct TorqueLoopMargin {
  double frequency_hz = 0.0;   ///< closed-loop natural frequency without delay [Hz]
  double zeta = 0.0;           ///< its damping ratio without delay
  double delay_margin = std::numeric_limits<double>::infinity();  ///< critical delay T_d [s]
  double crossover_hz = 0.0;   ///< frequency at which the loop goes unstable at T_d [Hz]
  /// Measurement delay in control ticks (beyond the hold's half tick) the loop tolerates.
  double TicksAt(double period) const { return (delay_margin - 0.5 * period) / period; }
};

/// Margin of (11) with gains k_T (dimensionless), k_S [s] on a joint with stiffness K [Nm/rad],
/// motor inertia B and link inertia I [kg m^2] (I <= 0 or infinite: blocked link).
TorqueLoopMargin ComputeTorqueLoopMargin(double K, double B, double I, double k_T, double k_S);

}  // namespace orbitank
