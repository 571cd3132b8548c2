// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Joint position controller, the paper's high-accuracy tracking mode (Sec. 5, Fig. 2):
// a state-feedback controller with position integrator on top of the torque loop (11).
//
//   e_q      = q_d - q_hat                       (q_hat = theta - K^-1 tau,
//   interpretation.md#sensors) tau_d    = K_P e_q + K_I integral(e_q) + D_P (q_d_dot - q_hat_dot) +
//   tau_ff        (outer loop) u        = (11)(tau_d) - K_D theta_dot (interpretation.md#table-1)
//
// K_D is Table 1's motor-velocity gain [Nm s/rad] (interpretation.md#table-1, negative values are
// positive feedback that cancel part of the K_S tau_dot damping / the viscous friction; used in
// this mode only). The paper prints no K_P/K_I/D_P (docs/interpretation.md#position-gains), so they
// are designed per joint from an inertia m_j (diagonal of M_sigma + (I+K_T)^-1 B at the
// configuration given to Design):  K_P = m omega_p^2, D_P = 2 zeta_p m omega_p, K_I = K_P omega_i.
// Anti-windup: the integral is clamped to |K_I integral| <= integral_limit and stops integrating
// in the direction that would deepen an active output saturation (conditional integration).
// Bumpless transfer: Preload(tau_d_now) sets the integral so that the first tau_d equals the
// torque that was applied before the switch (clamped to the integral limit).
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

struct JointPositionControllerParams {
  /// Table 1 column "K_D" [Nm s/rad] (interpretation.md#table-1); added as -K_D theta_dot to u.
  VectorX k_D = (VectorX(7) << -2.0, -4.0, -4.5, -2.0, -2.0, 0.0, 0.0).finished();
  double bandwidth_hz = 2.0;  ///< outer-loop bandwidth omega_p / 2 pi [Hz]
  double zeta_p = 1.0;        ///< outer-loop damping ratio
  double omega_i = 2.0;       ///< integrator corner K_I / K_P [1/s]
  /// |K_I integral| limit per joint [Nm]; empty: 20 % of the link effort limit.
  VectorX integral_limit;
  /// Explicit gains; when non-empty they replace the designed ones (size n each).
  VectorX K_P, K_I, D_P;

  /// omega_p [rad/s].
  double omega_p() const { return 2.0 * 3.14159265358979323846 * bandwidth_hz; }

  void Visit(ParamVisitor& v) {
    v("k_d", k_D, "Nm s/rad", "Table 1 K_D per joint (position mode only)");
    v("position_bandwidth_hz", bandwidth_hz, "Hz", "joint position loop bandwidth");
    v("position_damping_ratio", zeta_p, "", "joint position loop damping ratio");
    v("integrator_corner", omega_i, "1/s", "K_I / K_P of the position loop");
    v("k_p", K_P, "Nm/rad", "explicit position gains (n values); empty = designed");
    v("k_i", K_I, "Nm/(rad s)", "explicit integral gains; empty = designed");
    v("d_p", D_P, "Nm s/rad", "explicit position-loop damping; empty = designed");
  }
  /// Sizes against ctx.njoints; bandwidth, zeta_p > 0; omega_i, explicit gains >= 0.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class JointPositionController {
 public:
  /// effort_limit: link torque limits (for the default integral limit). Throws ConfigError.
  JointPositionController(int n, ConstRefVectorX effort_limit,
                          const JointPositionControllerParams& params);

  /// Designs K_P, D_P, K_I from per-joint inertias m (> 0) unless explicit gains were given.
  void Design(ConstRefVectorX joint_inertia);
  /// Integral := 0.
  void Reset();
  /// Bumpless transfer: choose the integral so that tau_d(q_d, q_hat, ...) equals tau_now.
  void Preload(ConstRefVectorX tau_now, ConstRefVectorX q_d, ConstRefVectorX dq_d,
               ConstRefVectorX q_hat, ConstRefVectorX dq_hat, ConstRefVectorX tau_ff);
  /// Outer loop -> tau_d; integrates over dt with anti-windup. `saturated` (size n, may be
  /// empty) marks joints whose last output hit a limit. Allocation-free.
  void Compute(ConstRefVectorX q_d, ConstRefVectorX dq_d, ConstRefVectorX tau_ff,
               ConstRefVectorX q_hat, ConstRefVectorX dq_hat, double dt,
               const Eigen::Ref<const Eigen::Array<bool, Eigen::Dynamic, 1>>& saturated,
               RefVectorX tau_d);
  /// -K_D theta_dot, the motor-level term of this mode.
  void MotorDamping(ConstRefVectorX dtheta, RefVectorX u_add) const;

  const VectorX& K_P() const { return K_P_; }
  const VectorX& K_I() const { return K_I_; }
  const VectorX& D_P() const { return D_P_; }
  const VectorX& k_D() const { return params_.k_D; }
  const VectorX& integral() const { return integral_; }

 private:
  JointPositionControllerParams params_;
  VectorX K_P_, K_I_, D_P_, limit_, integral_;
};

}  // namespace orbitank
