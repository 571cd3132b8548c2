// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint position controller, the paper's high-accuracy tracking mode (Sec. 5, Fig. 2): a state
// feedback controller with position integrator over the torque loop (11). Per joint, on the
// motor side (collocated; docs/controllers.md, "Joint position controller"):
//
//   z_dot    = q_d - q_hat                                    (position integral, anti-windup)
//   theta_d  = q_d + K^-1 tau_ff                              (motor reference of the deflection)
//   tau_d    = k_p (theta_d - theta) + k_d (q_d_dot - theta_dot) + k_i z + tau_ff
//              + K_D / (1 + K_T) q_d_dot                      (velocity feed-forward of K_D)
//   u        = (11)(tau_d) - K_D theta_dot                    (interpretation.md#table-1)
//
// Together with (11) this is full state feedback on (theta, theta_dot, tau, tau_dot) plus the
// integral; k_p, k_d, k_i are placed on each joint's two-mass model (state_feedback_design.hpp)
// from one bandwidth and one damping ratio at the configuration given to Design, unless explicit
// gains are set. A bandwidth the design cannot stabilize is rejected (ConfigError from the
// cascade's constructor, i.e. by `orbitank check`), at run time Design keeps the last gains.
// K_D is Table 1's motor-velocity gain [Nm s/rad] (used in this mode only).
// Anti-windup: |k_i z| <= integral_limit and no integration that deepens an active output
// saturation (conditional integration). Bumpless transfer: Preload(tau_now) sets z so that the
// first tau_d equals the torque applied before the switch.
#include <string>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/control/state_feedback_design.hpp"

namespace orbitank {

struct JointPositionControllerParams {
  /// Table 1 column "K_D" [Nm s/rad] (interpretation.md#table-1); added as -K_D theta_dot to u.
  VectorX k_D = (VectorX(7) << -2.0, -4.0, -4.5, -2.0, -2.0, 0.0, 0.0).finished();
  double bandwidth_hz = 4.0;  ///< omega / 2 pi of the placed cubic [Hz]
  double zeta_p = 1.0;        ///< damping ratio of its complex pair
  /// |k_i z| limit per joint [Nm]; empty: 20 % of the link effort limit.
  VectorX integral_limit;
  /// Explicit gains; when non-empty they replace the designed ones (size n each).
  VectorX K_P, K_I, D_P;

  /// omega [rad/s].
  double omega_p() const { return 2.0 * 3.14159265358979323846 * bandwidth_hz; }

  void Visit(ParamVisitor& v) {
    v("k_d", k_D, "Nm s/rad", "Table 1 K_D per joint (position mode only)");
    v("position_bandwidth_hz", bandwidth_hz, "Hz", "joint position loop bandwidth (placed poles)");
    v("position_damping_ratio", zeta_p, "", "joint position loop damping ratio");
    v("k_p", K_P, "Nm/rad", "explicit motor position gains (n values); empty = designed");
    v("k_i", K_I, "Nm/(rad s)", "explicit integral gains; empty = designed");
    v("d_p", D_P, "Nm s/rad", "explicit motor velocity gains; empty = designed");
  }
  /// Sizes against ctx.njoints; bandwidth, zeta_p > 0; explicit gains >= 0.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class JointPositionController {
 public:
  /// effort_limit: link torque limits (for the default integral limit); K_inv: 1/K per joint (0
  /// on a joint whose link estimate is its motor angle); k_T: (11)'s K_T. Throws ConfigError.
  JointPositionController(int n, ConstRefVectorX effort_limit, ConstRefVectorX K_inv,
                          ConstRefVectorX k_T, const JointPositionControllerParams& params);

  /// Places the poles of joint j (unless explicit gains were given). false (gains unchanged,
  /// reason()) if this bandwidth cannot be stabilized there.
  bool DesignJoint(int j, const TwoMassJoint& joint);
  /// Integral := 0.
  void Reset();
  /// Bumpless transfer: choose the integral so that tau_d(...) equals tau_now.
  void Preload(ConstRefVectorX tau_now, ConstRefVectorX q_d, ConstRefVectorX dq_d,
               ConstRefVectorX theta, ConstRefVectorX dtheta, ConstRefVectorX tau_ff);
  /// Outer loop -> tau_d; integrates q_d - q_hat over dt with anti-windup. `saturated` (size n,
  /// may be empty) marks joints whose last output hit a limit; `hold` (size n or empty) joints
  /// whose integral is frozen (a motor stuck at standstill, friction_observer.hpp: integrating
  /// against stiction would only wind up to a breakaway). Allocation-free.
  void Compute(ConstRefVectorX q_d, ConstRefVectorX dq_d, ConstRefVectorX tau_ff,
               ConstRefVectorX q_hat, ConstRefVectorX theta, ConstRefVectorX dtheta, double dt,
               const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& saturated,
               const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& hold,
               RefVectorX tau_d);
  /// -K_D theta_dot, the motor-level term of this mode.
  void MotorDamping(ConstRefVectorX dtheta, RefVectorX u_add) const;

  const VectorX& K_P() const { return K_P_; }
  const VectorX& K_I() const { return K_I_; }
  const VectorX& D_P() const { return D_P_; }
  const VectorX& k_D() const { return params_.k_D; }
  const VectorX& integral() const { return integral_; }
  const JointPositionControllerParams& params() const { return params_; }
  /// Why the last failed DesignJoint failed.
  const std::string& reason() const { return reason_; }

 private:
  /// tau_d without the integral term.
  double Proportional(int j, double q_d, double dq_d, double theta, double dtheta,
                      double tau_ff) const;

  JointPositionControllerParams params_;
  VectorX K_P_, K_I_, D_P_, limit_, integral_, K_inv_, kd_ff_;
  std::string reason_;
};

}  // namespace orbitank
