// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The energy tank as the port of the Cartesian impedance law, (32)-(35): one object owns the
// tank T with its valves (energy_tank.hpp) and every booking of the flows between the tank and
// the law. Per tick the law asks it once for the valve gamma (Gamma) and reports once the
// wrenches it applied (Report); after a model update it tells the new task inertia.
//
// Booking, at the start of each tick, of the work the forces held over the last tick did, with
// displacements that pair no force with its own measurement noise (tank_booking.hpp):
//   P_diss = -F_damp^T e_dot(t)                                     dissipation, (33) 2nd row
//   P_out  = (F_var + F_const)^T (e_dot(t - dt) + e_dot(t))/2 + (U(t) - U(t - dt)) / dt,
//   U = 1/2 e_x^T K_c_const e_x,
// i.e. the work of the variable force gamma F_var (35) plus the sampled-spring leak of K_c_const
// ("with the actually applied force", docs/controllers.md). With Phi cancelled (the law's
// coriolis_feedforward) the kinetic storage 1/2 e_d^T Lambda e_d changes at each model update
// by 1/2 e_d^T (Lambda - Lambda_prev) e_d: the Lambda_dot/2 of (34), booked as outflow.
// What was booked beyond the variable force's work is the reserve of the next valve decision
// (EnergyTank::Gamma's p_other).
// A jump of the reference (a step command) is not motion through the port: the energy it puts
// into the spring belongs to the reference, so the booking re-bases at the new reference instead
// of charging the jump to the tank. A jump is reference displacement that the reference's own
// twist does not explain (smooth trajectories differ from it by O(a dt^2), nanometres at 4 kHz).
#include <cstdint>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/control/energy_tank.hpp"

namespace orbitank {

/// The port's motion at a tick, as the law sees it (references into the law's state).
struct TankPortSample {
  const Isometry3& X_WT;  ///< TCP pose estimate
  const Isometry3& X_WD;  ///< desired pose
  const Vector6& V_D;     ///< desired twist
  const Vector6& e_dot;   ///< twist error V - V_D
  double U;               ///< spring storage 1/2 e_x^T K_c_const e_x [J]
  const Vector6& port;    ///< e_p: the twist error at the motor rate, where J^T F does work
};

class EnergyTankPort {
 public:
  /// Throws ConfigError for invalid tank parameters (EnergyTank).
  explicit EnergyTankPort(const EnergyTankParams& params);

  /// Activation: T = T(0) (keep_energy: T and its totals as they are - a re-activation after a
  /// safe hold must not refill the tank), nothing held, Lambda the task inertia in use.
  void Reset(const Matrix6& Lambda, bool keep_energy = false);
  /// A model update gave the task inertia Lambda (held until the next update); booked as (34)
  /// at the next tick. Call only when the law cancels Phi.
  void InertiaUpdated(const Matrix6& Lambda);
  /// Books the last tick's flows, then returns the valve gamma in [0, 1] (1 without tank) for
  /// the variable-stiffness wrench F_var at this tick. Sets kControlTankDeficit /
  /// kControlTankEmpty in *status. Allocation-free.
  double Gamma(const TankPortSample& x, const Vector6& F_var, double dt, std::uint32_t* status);
  /// The law's applied wrenches of this tick, before the output clamp `scale` (per axis): the
  /// damping -D_c e_d, the variable force F_var (scaled by gamma here) and the constant spring
  /// -A^T K_c_const e_x. Held until the next Gamma. Allocation-free.
  void Report(const TankPortSample& x, const Vector6& F_damp, const Vector6& F_var,
              const Vector6& F_const, double gamma, const Vector6& scale);

  const EnergyTank& tank() const { return tank_; }
  bool enabled() const { return tank_.params().enabled; }
  /// Online on/off (EnergyTank::SetEnabled). Switched on, the first tick books nothing: the
  /// forces held while it was off were not the tank's. Allocation-free.
  void SetEnabled(bool on);
  double p_diss() const { return p_diss_; }  ///< dissipation booked in the last interval [W]
  double p_out() const { return p_out_; }    ///< outflow booked in the last interval [W]

 private:
  /// Reference displacement per tick [m, rad] beyond its own twist that counts as a jump (step).
  static constexpr double kReferenceJumpTolerance = 1e-6;
  bool ReferenceJumped(const TankPortSample& x, double dt) const;
  void Book(const TankPortSample& x, double dt, std::uint32_t* status);

  EnergyTank tank_;
  // Held over the last tick: the applied forces and the poses at its start.
  bool have_prev_ = false;
  Vector6 Vd_prev_ = Vector6::Zero();
  Isometry3 Xd_prev_ = Isometry3::Identity();
  Vector6 e_dot_prev_ = Vector6::Zero();
  Vector6 F_damp_prev_ = Vector6::Zero(), F_var_prev_ = Vector6::Zero();
  Vector6 F_const_prev_ = Vector6::Zero();
  double U_prev_ = 0.0;
  double p_other_prev_ = 0.0;  // booked outflow of the last tick beyond the variable force [W]
  double p_diss_ = 0.0, p_out_ = 0.0;
  // Task inertia: the one in use and the one before the last model update.
  Matrix6 Lambda_ = Matrix6::Identity(), Lambda_prev_ = Matrix6::Identity();
  bool lambda_updated_ = false;  // a model update since the last tick
};

}  // namespace orbitank
