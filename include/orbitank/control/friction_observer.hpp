// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Friction observer in the style of Le Tien, Albu-Schaeffer, De Luca, Hirzinger (IROS 2008),
// docs/interpretation.md#friction-observer. It runs a nominal motor model inside the controller
//
//   B theta_n_dd + tau = u_c          (u_c = command without the friction estimate, tau measured)
//
// and feeds the mismatch back:
//   P-type:  tau_f_hat = -L B (theta_dot - theta_n_dot)              => tau_f_hat = L/(s+L) tau_f
//   PI-type: tau_f_hat = -B [L_v (theta_dot - theta_n_dot) + L_p (theta - theta_n)]
//            => tau_f_hat = (L_v s + L_p)/(s^2 + L_v s + L_p) tau_f
// (from B(theta_dd - theta_n_dd) = tau_f_hat - tau_f). Defaults (section 1.4): PI-type,
// omega_o = 2 pi 15 rad/s, zeta_o = 1: L_v = 2 zeta_o omega_o, L_p = omega_o^2 (P-type uses
// L = omega_o). The estimate is saturated to |tau_f_hat| <= max_estimate (default 1.5 tau_s,
// anti-stiction over-compensation guard). Disabled: tau_f_hat = 0.
//
// Standstill (docs/interpretation.md#friction-observer): a stuck motor (stick/slip friction holds
// it at theta_dot = 0) takes any |u - tau| below its stiction, so the mismatch above would only
// integrate the controller's effort and ramp the estimate to the breakaway level (windup, then a
// stick-slip hunt). While the motor is still (first-order filtered |theta_dot| below
// standstill_velocity) and the controller asks little of it (|u_c - tau| below standstill_effort)
// the nominal motor is therefore synchronized to the measured one and the estimate held in an
// offset that leaks to zero with leak_time: tau_f_hat stays continuous, decays into the true
// friction's static range and leaves |u - tau| to the controller. A larger effort on a stuck
// motor is a command to move: then the observer runs as usual and helps it break away. When the
// motor moves again the nominal model starts from the measured state (the offset keeps decaying).
//
// Per tick: Estimate() (uses the state of the nominal model), then Propagate(u_c) with the
// command actually applied minus the estimate (so torque saturation does not read as friction).
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

struct FrictionObserverParams {
  enum class Kind { kPType, kPIType };
  bool enabled = true;
  Kind kind = Kind::kPIType;
  /// Observer bandwidth omega_o / 2 pi [Hz]: 15 Hz (25 Hz cost the position mode its 4-tick
  /// delay margin, docs/interpretation.md "Delay").
  double frequency_hz = 15.0;
  double zeta_o = 1.0;  ///< observer damping ratio (PI-type)
  /// |tau_f_hat| limit per joint [Nm]; empty: 1.5 * stiction of the robot's drives.
  VectorX max_estimate;
  /// Nominal motor inertia B_hat per joint; empty: the robot's B.
  VectorX motor_inertia;
  /// Standstill detection [rad/s]: filtered |theta_dot| below it = the motor is still; 0 = off.
  double standstill_velocity = 2e-3;
  double standstill_effort = 1.0;  ///< [Nm] |u_c - tau| below it counts as "asks little"
  double leak_time = 0.2;          ///< [s] decay of the estimate at standstill, > 0

  /// omega_o [rad/s].
  double omega_o() const { return 2.0 * 3.14159265358979323846 * frequency_hz; }

  void Visit(ParamVisitor& v) {
    v("friction_observer", enabled, "", "observer-based friction compensation");
    v("observer_kind", kind, "", "p or pi observer");
    v("observer_frequency_hz", frequency_hz, "Hz", "friction observer bandwidth omega_o / 2 pi");
    v("observer_damping_ratio", zeta_o, "", "PI observer damping ratio");
    v("observer_standstill_velocity", standstill_velocity, "rad/s",
      "motor still below this |theta_dot| (observer held, estimate leaks); 0 = off");
    v("observer_standstill_effort", standstill_effort, "Nm",
      "standstill only while |u_c - tau| is below this");
    v("observer_leak_time", leak_time, "s", "decay time of the estimate at standstill");
  }
  /// 0 < frequency < control rate / 4, zeta_o > 0, optional per-joint lists sized and >= 0.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

constexpr EnumTable<FrictionObserverParams::Kind, 2> EnumNamesOf(FrictionObserverParams::Kind) {
  return {
      {{"p", FrictionObserverParams::Kind::kPType}, {"pi", FrictionObserverParams::Kind::kPIType}}};
}

class FrictionObserver {
 public:
  /// B: nominal motor inertia (used when params.motor_inertia is empty); max_default: the
  /// saturation used when params.max_estimate is empty. Throws ConfigError on bad values.
  FrictionObserver(ConstRefVectorX B, ConstRefVectorX max_default,
                   const FrictionObserverParams& params);

  /// theta_n = theta, theta_n_dot = theta_dot, estimate 0.
  void Reset(ConstRefVectorX theta, ConstRefVectorX dtheta);
  /// Computes tau_f_hat from the nominal state and the measurement. Allocation-free.
  const VectorX& Estimate(ConstRefVectorX theta, ConstRefVectorX dtheta);
  /// Advances the nominal motor B theta_n_dd = u_c - tau over dt (exact for a held u_c, tau);
  /// at standstill synchronizes it to the last measurement and leaks the estimate.
  void Propagate(ConstRefVectorX u_c, ConstRefVectorX tau, double dt);
  /// Standstill handling on/off at run time, for every joint.
  void SetStandstillHold(bool on) { hold_.setConstant(on); }
  /// Per joint (the cascade: in position mode, the joints whose reference is at rest and that are
  /// near it; the impedance mode keeps the plain observer, whose estimate at rest its tests rely
  /// on). A mask of another size than n is ignored (no allocation).
  void SetStandstillHold(const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& hold) {
    if (hold.size() == hold_.size()) hold_ = hold;
  }
  /// Joints detected still at the last Propagate.
  const Eigen::Array<bool, Eigen::Dynamic, 1>& still() const { return still_; }

  const VectorX& estimate() const { return tau_f_hat_; }
  const VectorX& nominal_position() const { return theta_n_; }
  const VectorX& nominal_velocity() const { return dtheta_n_; }
  double L_v() const { return L_v_; }
  double L_p() const { return L_p_; }
  bool enabled() const { return params_.enabled; }

 private:
  FrictionObserverParams params_;
  VectorX B_, max_;
  double L_v_ = 0.0, L_p_ = 0.0;
  VectorX theta_n_, dtheta_n_, tau_f_hat_, offset_, speed_, theta_, dtheta_;
  Eigen::Array<bool, Eigen::Dynamic, 1> still_, hold_;
};

}  // namespace orbitank
