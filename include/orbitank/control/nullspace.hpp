// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Null-space part of the impedance controller, eqs. (13a), (14), (22)-(24):
//
//   tau_d = J^T F_c + N tau_n                                           (13a)
//   tau_n = K_n (q_n - q) - D_n q_dot                                   (14)
//   M_sigma = (M + (I + K_T)^-1 B) - M_c^T M_b^-1 M_c                   (22)
//   Lambda_sigma = (J M_sigma^-1 J^T)^-1                                (24)
//   N = I - J^T Lambda_sigma J M_sigma^-1                               (23)
//
// so that J M_sigma^-1 N = 0 (dynamic consistency: tau_n produces no TCP acceleration in the
// reduced model). Under assumption P.4 (law (36)) the same formulas are used with the fixed-base
// J and M + (I+K_T)^-1 B instead of J_gen and M_sigma. With a damped (singularity-robust)
// Lambda the identity holds up to the damping. Note (Dietrich et al. 2017): the projected
// null-space torque is not passive in general; K_n, D_n are kept small by default.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

/// N = I - J^T Lambda J M^-1 (23) with JMinv = J M^-1 (6 x n) given. N must be n x n.
/// Allocation-free when `scratch` (6 x n) is pre-sized.
void ComputeNullspaceProjector(const Eigen::Ref<const Matrix6X>& J, const Eigen::Ref<const Matrix6X>& JMinv,
                               const Matrix6& Lambda, Eigen::Ref<MatrixX> N, Matrix6X& scratch);

struct NullspaceParams {
  double stiffness = 10.0;   ///< K_n = stiffness I [Nm/rad]
  double damping = 4.0;      ///< D_n = damping I [Nm s/rad]
  VectorX q_n;               ///< equilibrium; empty: q at activation

  void Visit(ParamVisitor& v) {
    v("nullspace_stiffness", stiffness, "Nm/rad", "K_n of (14)");
    v("nullspace_damping", damping, "Nm s/rad", "D_n of (14)");
  }
  /// Gains >= 0; q_n empty or sized.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

class NullspaceTask {
 public:
  /// Throws ConfigError for negative gains or a wrong q_n size.
  NullspaceTask(int n, const NullspaceParams& params);
  void Reset(ConstRefVectorX q_now);
  void SetPosture(ConstRefVectorX q_n) { q_n_ = q_n; }
  /// (14) tau_n = K_n (q_n - q) - D_n q_dot. Allocation-free.
  void Compute(ConstRefVectorX q, ConstRefVectorX dq, RefVectorX tau_n) const;
  const VectorX& posture() const { return q_n_; }
  /// Online change of K_n, D_n (>= 0, a timed event): reached over ramp_time [s] along the C^1
  /// ramp (smooth_step.hpp; <= 0: at once). Returns false (no change) for invalid gains.
  bool Retarget(double stiffness, double damping, double ramp_time);
  /// Advances a ramp by dt (every control tick). Allocation-free.
  void Advance(double dt);
  double stiffness() const { return params_.stiffness; }
  double damping() const { return params_.damping; }

 private:
  NullspaceParams params_;  // the gains in use (during a ramp: between from_ and to_)
  double from_k_ = 0.0, from_d_ = 0.0, to_k_ = 0.0, to_d_ = 0.0;
  double progress_ = 1.0, ramp_time_ = 0.0;
  VectorX q_n_;
  bool fixed_posture_ = false;
};

}  // namespace orbitank
