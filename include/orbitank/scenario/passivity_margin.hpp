// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Worst-interval passivity margins of a run (docs/controllers.md, "Passivity margins of a run").
// A loop is passive over [t1, t2] if the energy that entered through its ports covers the growth
// of its storage: W(t1, t2) >= S(t2) - S(t1). With m(t) = W(0, t) - (S(t) - S(0)) the worst
// interval is  min_t [m(t) - max_{s <= t} m(s)]  (passive: >= 0); a margin taken from t = 0 only
// lets early dissipation hide later generation. Two books, both reported:
//  - controller: S = V1 of (38) (with tank) or (31) (without), port e_dot^T F_ext, from the
//    controller's own estimates (the check (39)); reported also with the torque loop's power
//    -q_dot^T D_s tau_dot into the links as a named port (the loop (11) that V1's rigid model
//    does not contain, docs/controllers.md "Passivity on the plant");
//  - true energy: S = the plant's physical energy (links, base, motors, joint springs, contact
//    springs, target, gravity, friction bristles; energy_ledger.hpp) + the controller's storage:
//    the virtual spring 1/2 e^T K e, the tank T, the torque loop's -1/2 dtheta^T (B - B_theta)
//    dtheta ((11) shapes the motor inertia B to B_theta = (I + K_T)^-1 B) and the gravity
//    compensation's -U_g(q) - tau^T K^-1 g(q) + 1/2 g^T K^-1 g (docs/interpretation.md,
//    "True energy book"); ports: the scripted external wrenches, the base attitude control and
//    the moving reference F_c^T V_D. Two more ports of the closed loop generate energy outside
//    every storage; their work is reported and a second ("explained") true margin counts them:
//    - torque loop: (11)'s -D_s tau_dot acts on the motor only; its part -q_dot^T D_s tau_dot
//      reaches the links (the rest, -(dtheta - dq)^T D_s K (dtheta - dq), dissipates);
//    - base reaction: the virtual spring is anchored in the world, but its reaction acts on the
//      free-floating base: -F_c^T V_base,TCP (zero on a fixed base; what P.4 neglects for (36);
//      law (27) contains it, so it is no port there).
// Add() allocates nothing.
#include <limits>

#include "orbitank/scenario/energy_book_terms.hpp"

namespace orbitank {

/// min over t2 of m(t2) - max_{t1 <= t2} m(t1), fed one m(t) per sample; with tags (kTags
/// cumulative port works), also each tag's change over the worst interval.
class WorstInterval {
 public:
  static constexpr int kTags = 3;
  void Add(double t, double m, const double* tags = nullptr);
  /// Change of tag i over the worst interval [t_start, t_end].
  double tag_change(int i) const { return d_tag_[i]; }
  double worst() const { return worst_; }
  double t_start() const { return t1_; }  ///< start of the worst interval [s]
  double t_end() const { return t2_; }    ///< end of the worst interval [s]

 private:
  bool first_ = true;
  double max_m_ = 0.0, t_max_ = 0.0, worst_ = 0.0, t1_ = 0.0, t2_ = 0.0;
  double tag_at_max_[kTags] = {}, d_tag_[kTags] = {};
};

/// One control tick for the two books (world frame, ground truth from the plant).
struct PassivitySample {
  double t = 0.0;
  bool impedance = true;  ///< impedance mode (position mode has no storage to check)
  // controller book
  double ctrl_storage = 0.0;     ///< V1 (38) or (31) [J]
  double ctrl_port_power = 0.0;  ///< e_dot^T F_ext [W]
  bool reference_jump = false;   ///< x_d stepped since the last sample: its storage jump is removed
  double torque_loop_power = 0.0;  ///< -q_dot^T D_s tau_dot [W]
  // true book
  double plant_energy = 0.0;            ///< EnergyLedger::Total() [J]
  double plant_port_work = 0.0;         ///< cumulative external + base control work (ledger) [J]
  double virtual_spring = 0.0;          ///< 1/2 e^T K e of the controller [J]
  double tank_energy = 0.0;             ///< T [J] (0 without tank)
  double gravity_storage = 0.0;         ///< the gravity compensation's storage [J] (0 in orbit)
  double torque_loop_storage = 0.0;     ///< -1/2 dtheta^T (B - B_theta) dtheta [J]
  double reference_power = 0.0;         ///< F_c^T V_D [W]
  double base_reaction_power = 0.0;     ///< -F_c^T V_base,TCP [W]
  double feedforward_base_power = 0.0;  ///< its feed-forward share -F_ff^T V_base,TCP [W]
  double nullspace_power = 0.0;         ///< dtheta^T N tau_n [W]
  double ledger_residual = 0.0;         ///< EnergyLedger::Residual() [J]
};

struct PassivityMargins {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  double ctrl_interval = kNaN;  ///< worst interval, controller book [J]
  double ctrl_interval_t1 = kNaN, ctrl_interval_t2 = kNaN;
  double ctrl_interval_loop = kNaN;  ///< the same with the torque loop as a port [J]
  double torque_loop_work = kNaN;    ///< int -q_dot^T D_s tau_dot at the end [J]
  double true_energy = kNaN;         ///< worst interval, true book [J]
  double true_energy_t1 = kNaN, true_energy_t2 = kNaN;
  /// The verdict's margin: the true book with the named ports (torque loop, base reaction,
  /// null space) [J], and each port's work over its worst interval [J].
  double true_energy_explained = kNaN;
  double true_energy_explained_t1 = kNaN, true_energy_explained_t2 = kNaN;
  double explained_loop = kNaN, explained_base = kNaN, explained_nullspace = kNaN;
  /// Each named port's largest generation over any interval, max_{t1 <= t2} W(t2) - W(t1)
  /// [J] (>= 0): what the port supplied at most; the verdict bounds it (verdict.hpp).
  double generation_loop = kNaN, generation_base = kNaN, generation_nullspace = kNaN;
  double base_reaction_work = kNaN;      ///< int -F_c^T V_base,TCP at the end [J]
  double feedforward_base_work = kNaN;   ///< its feed-forward share at the end [J]
  double nullspace_work = kNaN;          ///< int dtheta^T N tau_n at the end [J]
  double reference_work = kNaN;          ///< int F_c^T V_D at the end [J]
  double energy_balance_residual = 0.0;  ///< max |ledger residual| (plant integration) [J]
};

class PassivityBook {
 public:
  void Add(const PassivitySample& s);
  PassivityMargins Result() const;
  /// Running m(t) of the true book [J] (for the log).
  double true_margin_now() const { return true_now_; }

 private:
  bool first_ = true;
  double t_prev_ = 0.0;
  PortWork ctrl_work_, ref_work_, base_work_, loop_work_, ffb_work_, null_work_;
  StorageChange ctrl_storage_, true_storage_;
  double port0_ = 0.0;
  double true_now_ = 0.0;
  bool impedance_ = false;
  WorstInterval ctrl_, ctrl_loop_, true_, explained_;
  WorstInterval port_gen_[WorstInterval::kTags];  ///< on -W of each port: its generation
  double max_residual_ = 0.0;
};

}  // namespace orbitank
