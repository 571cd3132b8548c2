// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Pole-placement design of the joint position controller's motor-side state feedback on each
// joint's two-mass model, with the torque loop (11) as its inner part (docs/controllers.md,
// "Joint position controller"):
//
//   link    M q_dd = tau,   tau = K (theta - q)                      (3), link side of (2)
//   motor   B theta_dd + tau = u                                     (1), friction compensated
//   (11)    u = (1 + K_T) tau_d - K_T tau - K_S tau_dot - K_D theta_dot
//   outer   tau_d = k_p (theta_d - theta) + k_d (theta_d_dot - theta_dot) + k_i z,
//           z_dot = q_d - q_hat           (q_hat = theta - K^-1 tau; theta on a joint without
//                                          torque feedback, docs/interpretation.md#delay)
//
// i.e. full state feedback on (theta, theta_dot, tau, tau_dot) with position integral action,
// where Table 1 fixes the tau, tau_dot and extra theta_dot gains. The closed loop (5th order) has
//
//   c(s) = s (M s^2 + K)(B s^2 + K_D s) + K M s^3 (1 + K_T + K_S s)
//          + (1 + K_T) [(k_p s + k_d s^2)(M s^2 + K) + k_i K]        (K replaced by M s^2 + K
//                                                                     when z integrates theta)
//
// linear in (k_p, k_d, k_i). They are chosen so that c(s) contains the dominant cubic
// d(s) = (s^2 + 2 zeta omega s + omega^2)(s + omega) (remainder of c / d = 0: three linear
// equations); the quotient c / d is the quadratic of the two remaining (torque-loop) poles, which
// must be stable, else the bandwidth is rejected with the reason.
#include <string>

namespace orbitank {

/// One joint as the design sees it (link-side units).
struct TwoMassJoint {
  double M = 1.0;                ///< link inertia seen by the joint [kg m^2]
  double B = 1.0;                ///< motor inertia [kg m^2]
  double K = 1e4;                ///< joint stiffness [Nm/rad]
  double k_T = 0.0, k_S = 0.0;   ///< (11) gains (dimensionless, s)
  double k_D = 0.0;              ///< extra motor velocity gain [Nm s/rad]
  bool integrate_motor = false;  ///< z integrates theta instead of q_hat
};

struct StateFeedbackDesign {
  double k_p = 0.0, k_d = 0.0, k_i = 0.0;  ///< [Nm/rad], [Nm s/rad], [Nm/(rad s)]
  bool ok = false;
  /// The two remaining closed-loop poles: natural frequency [rad/s] and damping ratio.
  double residual_frequency = 0.0, residual_damping = 0.0;
  std::string reason;  ///< why not ok (empty when ok)
};

/// Places the dominant cubic at omega [rad/s] with damping zeta. Not real-time (std::string).
StateFeedbackDesign DesignStateFeedback(const TwoMassJoint& joint, double omega, double zeta);

}  // namespace orbitank
