// Noise-robust bookkeeping of the tank flows; see tank_booking.hpp.
#include "orbitank/control/tank_booking.hpp"

#include <algorithm>

namespace orbitank {

TankBooking BookHeldForces(const Vector6& F_damp, const Vector6& F_var, const Vector6& F_const,
                           const Vector6& e_dot_prev, const Vector6& e_dot, double dU, double dt) {
  TankBooking b;
  const Vector6 v_mid = 0.5 * (e_dot_prev + e_dot);  // dX / dt of the spring forces
  const double diss = -F_damp.dot(e_dot);               // e_d^T D_c e_d, noise paired after
  b.p_var = F_var.dot(v_mid);
  b.p_diss = std::max(diss, 0.0);
  b.p_out = b.p_var + F_const.dot(v_mid) + dU / dt + std::max(-diss, 0.0);
  return b;
}

}  // namespace orbitank
