// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Energy tank of eqs. (32)-(35) with the additions of docs/interpretation.md#tank.
//
//   T = x_t^2 / 2                                                              (32)
//   Lambda e_dd + D_var e_d + K_c_const e_x - w x_t = F_ext                    (33), first row
//   x_t_dot = delta/x_t e_d^T D_var e_d - w^T e_d                              (33), second row
//   w = -(K_c - K_c_const) e_x / x_t  if T >= epsilon, else 0                  (35)
//
// The tank integrates T directly (no 1/x_t):  T_dot = sigma(T) delta P_diss - P_out with
//   P_diss = e_d^T D_c e_d >= 0           (dissipation of the impedance damping, flow in)
//   P_out  = e_d^T (w x_t)_applied        (power the variable stiffness delivers; < 0 fills)
// Valves (smooth, C^1, no torque jumps):
//   sigma(T) = 1 below T_max - band, 1/2 (1 + cos(pi (T - T_max + band)/band)) up to T_max, 0 above
//   gamma(T) = 0 at/below epsilon, 1/2 (1 - cos(pi (T - epsilon)/band)) up to epsilon + band, 1
//   above
// T is capped at T_max (energy returned above it is dropped: a loss, so still passive).
// The applied variable force is gamma * F_var with F_var = -A^T (K_c - K_c_const) e_x, and
// gamma is further limited so that one tick can not draw T below epsilon (discrete bookkeeping).
// Passivity claim (39): V1 = 1/2 e_d^T Lambda e_d + 1/2 e_x^T K_c_const e_x + T,
//   V1(t) - V1(0) <= integral e_d^T F_ext dt (checked numerically in the tests).
// Defaults (interpretation.md#tank): T(0) = 2 J, T_max = 10 J, epsilon = 0.1 J, band = 0.1 J, delta
// = 1.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

struct EnergyTankParams {
  bool enabled = true;  ///< false: the variable stiffness is applied unconditionally (no passivity)
  double initial_energy = 2.0;  ///< T(0) [J], > epsilon
  double max_energy = 10.0;     ///< T_max [J]
  double epsilon = 0.1;         ///< epsilon [J], > 0
  double band = 0.1;            ///< width of the smooth valves [J]
  double delta = 1.0;           ///< 0 < delta <= 1, share of the dissipation stored

  void Visit(ParamVisitor& v) {
    v("enabled", enabled, "", "energy tank (32)-(35); false = K_c(q) applied without tank");
    v("initial_energy", initial_energy, "J", "T(0)");
    v("max_energy", max_energy, "J", "T_max: no filling above");
    v("epsilon", epsilon, "J", "epsilon of (35): no extraction below");
    v("band", band, "J", "width of the smooth switches near epsilon and T_max");
    v("delta", delta, "", "delta of (33): fraction of dissipated energy stored, 0 < delta <= 1");
  }
  /// 0 < epsilon < T(0) <= T_max, band > 0, T_max - band > epsilon + band, 0 < delta <= 1.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class EnergyTank {
 public:
  /// Throws ConfigError unless 0 < epsilon < T(0) <= T_max, band > 0, 0 < delta <= 1.
  explicit EnergyTank(const EnergyTankParams& params);

  void Reset();
  /// Extraction valve for a variable-force power demand p_var = e_d^T F_var over dt: gamma in
  /// [0, 1] (smooth in T, capped so T stays >= epsilon). Returns 1 if the tank is disabled.
  /// p_other: the outflow expected over the same tick that the valve cannot stop (the booked
  /// non-variable part of the last tick: sampled-spring leak, Lambda update), kept in reserve.
  double Gamma(double p_var, double dt, double p_other = 0.0) const;
  /// Filling valve sigma(T) in [0, 1].
  double Sigma() const;
  /// T += dt (sigma delta p_diss - p_out), then clamped to [0, T_max]. Allocation-free. Energy
  /// the clamp at 0 would create is not hidden: it accumulates in deficit().
  void Integrate(double p_diss, double p_out, double dt);

  double energy() const { return T_; }            ///< T [J]
  double state() const;                           ///< x_t = sqrt(2 T)
  double last_inflow() const { return p_in_; }    ///< sigma delta P_diss [W]
  double last_outflow() const { return p_out_; }  ///< P_out [W]
  double last_gamma() const { return gamma_; }
  double last_sigma() const { return sigma_; }
  double energy_in() const { return E_in_; }    ///< integral of inflow [J]
  double energy_out() const { return E_out_; }  ///< integral of outflow [J]
  double deficit() const { return deficit_; }   ///< booked outflow T could not cover [J]
  void set_last_gamma(double g) { gamma_ = g; }
  /// Online on/off (a timed event): off, gamma = 1 and nothing is booked (T is held); on, the
  /// valves and the booking resume from the held T.
  void SetEnabled(bool on) { params_.enabled = on; }
  const EnergyTankParams& params() const { return params_; }

 private:
  EnergyTankParams params_;
  double T_ = 0.0, p_in_ = 0.0, p_out_ = 0.0, gamma_ = 1.0, sigma_ = 1.0, E_in_ = 0.0, E_out_ = 0.0,
         deficit_ = 0.0;
};

}  // namespace orbitank
