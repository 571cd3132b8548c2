// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the energy tank (32)-(35) is charged for the forces the impedance law held over the last
// tick, robust to measurement noise (docs/interpretation.md, "Noise-robust tank bookkeeping").
//
// The work of a force held over [t_k, t_k+1] is F_k^T dX. dX taken from the measured pose
// difference carries the pose noise n_k+1 - n_k, and F_k = -K (e + n_k) carries -K n_k: their
// product has the mean sigma^2 tr K per tick, a steady drain at standstill (0.1 J/s with the
// robustness noise), and the rectified (clamped at 0) damping term fills the tank falsely. So
// every force is paired with a displacement measured after it was computed (independent noise,
// no bias), taken from the twist, whose noise integrated over a tick (sigma_v dt, 1e-7 m) is
// a thousand times smaller than the pose's (1e-4 m):
//   P_diss = -F_damp,k^T e_dot_k+1                                  (33) 2nd row, e_d^T D e_d
//   P_out  = (F_var,k + F_const,k)^T (e_dot_k + e_dot_k+1)/2 + (U_k+1 - U_k)/dt
// The spring storage U = 1/2 e_x^T K_c_const e_x itself comes from the pose (it telescopes: its
// noise never accumulates), so P_out is still the work of gamma F_var (35) plus the
// sampled-spring leak of K_c_const. A negative P_diss (noise or a reversal within the tick) is
// outflow, not a dropped inflow.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

struct TankBooking {
  double p_diss = 0.0;  ///< dissipation of the damping, >= 0 [W]
  double p_out = 0.0;   ///< outflow: variable force, spring leak, negative dissipation [W]
  double p_var = 0.0;   ///< the part of p_out that is the variable force's work [W]
};

/// The flows of one tick from the held (applied) wrenches, the twist errors at its start and
/// end, and the change dU of the constant spring's storage. Allocation-free.
TankBooking BookHeldForces(const Vector6& F_damp, const Vector6& F_var, const Vector6& F_const,
                           const Vector6& e_dot_prev, const Vector6& e_dot, double dU, double dt);

}  // namespace orbitank
