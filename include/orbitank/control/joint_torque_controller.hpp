// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint torque controller, eq. (11) of the paper (inner loop of Fig. 2):
//
//   u = K_T (tau_d - tau) - K_S tau_dot + tau_d + tau_f_hat                      (11)
//
// K_T: dimensionless diagonal ("K_T K^-1" column of Table 1, interpretation.md#table-1); K_S:
// diagonal in seconds
// ("K_S K^-1" column). tau_f_hat is the friction estimate of the observer (friction_observer.hpp),
// 0 when the observer is off. Inserted into the motor dynamics B theta_dd + tau + tau_f = u (1)
// it shapes the motor inertia:  B_theta theta_dd + tau + D_s tau_dot = tau_d with
// B_theta = (I + K_T)^-1 B and D_s = (I + K_T)^-1 K_S, which is why (13)/(22) carry (I+K_T)^-1 B.
// With the link blocked (q = const) the loop is (B/K) tau_dd + (K_S + K_D/K) tau_dot
// + (1 + K_T) tau = (1 + K_T) tau_d: omega_c = sqrt((1+k_T) K / B),
// zeta = (k_S K + k_D) / (2 sqrt((1+k_T) K B))  (docs/interpretation.md#table-1; k_D is the
// motor-velocity gain the position mode adds, joint_position_controller.hpp).
//
// tau_dot: the measured (filtered) Measurement::dtau by default, or, with
// dtau_filter_cutoff_hz > 0, a first-order filtered difference of tau computed here.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

struct JointTorqueControllerParams {
  /// "K_T K^-1" (dimensionless, > -1): Table 1, except joint 7 = 0 (below).
  VectorX k_T = (VectorX(7) << 1.590, 4.966, 4.461, 2.495, 2.709, 1.940, 0.0).finished();
  /// "K_S K^-1" [s], >= 0: Table 1 with joint 4 = 0.016764 (the printed 0.0016764 is a dropped
  /// digit: zeta 0.06, delay margin 2.1 ticks) and joint 7 = 0. Joint 7's only elastic mode
  /// (510 Hz, link 7 with 0.001 kg m^2) is beyond what (11) can damp with more than 1.3 ticks
  /// of measurement delay, so its torque loop is off (docs/interpretation.md, "Delay").
  VectorX k_S = (VectorX(7) << 0.0068798, 0.0182072, 0.0083539, 0.016764, 0.0221534, 0.0060800, 0.0)
                    .finished();
  /// 0: use Measurement::dtau; > 0: differentiate tau here with this first-order cutoff [Hz].
  double dtau_filter_cutoff_hz = 0.0;

  void Visit(ParamVisitor& v) {
    v("k_t", k_T, "", "Table 1 K_T K^-1 per joint (dimensionless, > -1)");
    v("k_s", k_S, "s", "Table 1 K_S K^-1 per joint");
    v("dtau_filter_hz", dtau_filter_cutoff_hz, "Hz",
      "0: measured torque rate; > 0: differentiate tau");
  }
  /// Sizes against ctx.njoints, k_T > -1, k_S >= 0, 0 <= cutoff < control rate / 2.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;

  /// Table 1 exactly as printed (joint 4 K_S = 0.0016764, joint 7 with its loop).
  static JointTorqueControllerParams Table1Printed() {
    JointTorqueControllerParams p;
    p.k_T[6] = 1.521;
    p.k_S[3] = kTable1JointFourKsPrinted;
    p.k_S[6] = 0.0053030;
    return p;
  }
  static constexpr double kTable1JointFourKsPrinted = 0.0016764;
};

/// The intended joint-4 K_S of Table 1 (the default; a dropped digit in print): zeta ~0.63.
inline constexpr double kTable1JointFourKsCorrected = 0.016764;

class JointTorqueController {
 public:
  /// Throws ConfigError on wrong sizes, k_T <= -1, k_S < 0 or non-finite values.
  JointTorqueController(int n, const JointTorqueControllerParams& params);

  /// Resets the tau derivative filter to the measured tau (no output jump).
  void Reset(ConstRefVectorX tau);
  /// The tau_dot the loop uses this tick (filtered difference or the measured dtau).
  void UpdateTorqueRate(ConstRefVectorX tau, ConstRefVectorX dtau_measured, double dt);
  const VectorX& torque_rate() const { return dtau_; }

  /// (11): u = K_T (tau_d - tau) - K_S tau_dot + tau_d + tau_f_hat. Allocation-free.
  void Compute(ConstRefVectorX tau_d, ConstRefVectorX tau, ConstRefVectorX tau_f_hat,
               RefVectorX u) const;

  /// Closed-loop natural frequency and damping ratio with the link blocked (section 3.4),
  /// for stiffness K, motor inertia B and an extra motor-velocity gain k_D of joint j.
  double BlockedLinkFrequency(int j, double K, double B) const;
  double BlockedLinkDamping(int j, double K, double B, double k_D) const;

  const JointTorqueControllerParams& params() const { return params_; }

 private:
  JointTorqueControllerParams params_;
  VectorX dtau_;
  VectorX tau_prev_;
  bool have_prev_ = false;
};

}  // namespace orbitank
