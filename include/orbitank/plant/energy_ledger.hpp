// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Energy accounting of the plant (docs/plant.md, "Energy accounting"). Stored energies are
// evaluated at the current state; works and dissipations are integrated along the trajectory with
// the same RK4 quadrature as the state, and are cumulative since the last Plant::Reset [J].
//
// Balance (closes to integration accuracy):
//   Total() - initial_energy
//     = actuator_work + base_control_work + external_work
//       - friction_dissipation - damping_dissipation - contact_dissipation
namespace orbitank {

struct EnergyLedger {
  // --- stored energy at the current state [J] ------------------------------------------------
  double kinetic_links = 0.0;       ///< base + links, 1/2 v^T M_s v, eq. (4)
  double kinetic_motors = 0.0;      ///< 1/2 dtheta^T B dtheta, eq. (1)
  double kinetic_target = 0.0;      ///< free-floating target body
  double spring_potential = 0.0;    ///< 1/2 (theta - q)^T K (theta - q), eq. (3)
  double gravity_potential = 0.0;   ///< -m g . c (fixed base with gravity; 0 in orbit)
  double contact_potential = 0.0;   ///< 1/2 k d^2 of every active wall / target contact
  double friction_potential = 0.0;  ///< 1/2 sigma0 z^2 of the LuGre bristles
  double initial_energy = 0.0;      ///< Total() at the last Reset

  // --- cumulative since Reset [J] --------------------------------------------------------------
  double actuator_work = 0.0;      ///< integral of u^T dtheta
  double base_control_work = 0.0;  ///< integral of tau_B^T omega_B (base attitude control)
  double external_work = 0.0;      ///< integral of F^T V_F over the scripted wrenches
  /// integral of tau_f^T dtheta (+ kinetic energy removed at sticking)
  double friction_dissipation = 0.0;
  double damping_dissipation = 0.0;  ///< integral of (dtheta - dq)^T D_j (dtheta - dq)
  double contact_dissipation = 0.0;  ///< contact damping and friction (>= 0)

  /// Sum of the stored energies.
  double Total() const;
  /// Energy supplied minus energy dissipated since Reset.
  double NetInput() const;
  /// Balance error: (Total() - initial_energy) - NetInput(); ~0 up to integration error.
  double Residual() const;

  /// Indices of the integrated flows (the order of AddFlows' argument).
  enum Flow { kActuator, kBaseControl, kExternal, kFriction, kDamping, kContact, kNumFlows };
  /// Adds the integrated flows of one step, in the order of Flow.
  void AddFlows(const double* flows);
  /// Zeroes the cumulative flows and sets initial_energy = Total().
  void Restart();
};

}  // namespace orbitank
