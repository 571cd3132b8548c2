// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Cartesian stiffness and damping of eq. (7), in the modes of interpretation.md#table-2:
//
//   Lambda = P Q,   K_c = P K_w^2 Q,   D_c = 2 P D_xi K_w Q                            (7)
//
// kNominal (default, interpretation.md#table-2): at activation (configuration q0) solve the
// generalized eigenproblem of
//   K_d = diag(stiffness) (Table 2: 800 N/m, 200 Nm/rad) against Lambda0 = Lambda(q0):
//   L = chol(Lambda0), L^-1 K_d L^-T = U diag(k_w^2) U^T, Q0 = U^T L^T (so Q0^T Q0 = Lambda0,
//   Q0^T K_w^2 Q0 = K_d). Fix K_w and the orthogonal R = Q0 Lambda0^-1/2. Online:
//   Q(q) = R Lambda(q)^1/2, P = Q^T. Then K_c(q0) = K_d exactly (Table 2) and K_c(q) follows
//   Lambda(q) elsewhere (this variation is the non-passive part the tank pays for).
// kConstant: K_c = K_d for all q; D_c = 2 Q^T diag(xi_i k_i) Q by double diagonalization on the
//   current Lambda(q) (Q from the generalized eigenproblem at every model update). Passive
//   without a tank (damping variation is always passive).
// kLiteral: Table 2 numbers read as K_w^2 [s^-2], Q = Lambda^1/2: K_c = Lambda^1/2 K_w^2
// Lambda^1/2.
//
// K_c_const (eqs. (35)/(36), K_c_min of (8)): a constant SPD matrix the tank's storage V1 uses.
//   Default: K_c_const = k_const_scale * K_c(q0) (scale 0.5), or the explicit matrix K_const.
//   Rationale: over a slow space-arm task Lambda(q) changes by much less than a factor 2, so
//   half the activation stiffness stays below K_c(q); the diagnostics report
//   min eig(K_c(q) - K_c_const) so a violated bound is visible. (Passivity does not depend on the
//   bound: the tank pays for K_c - K_c_const of either sign; the bound only decides that an empty
//   tank makes the robot softer, not stiffer.) In kConstant mode K_c_const = K_d.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

enum class ImpedanceGainMode { kNominal, kConstant, kLiteral };
constexpr EnumTable<ImpedanceGainMode, 3> EnumNamesOf(ImpedanceGainMode) {
  return {{{"nominal", ImpedanceGainMode::kNominal},
           {"constant", ImpedanceGainMode::kConstant},
           {"literal", ImpedanceGainMode::kLiteral}}};
}

struct ImpedanceGainParams {
  ImpedanceGainMode mode = ImpedanceGainMode::kNominal;
  /// Table 2 "K_w" row: K_d [N/m, Nm/rad] (kNominal, kConstant) or K_w^2 [s^-2] (kLiteral).
  Vector6 stiffness = (Vector6() << 800, 800, 800, 200, 200, 200).finished();
  /// Table 2 "D_xi" row, 0 < xi.
  Vector6 damping_ratio = Vector6::Constant(0.7);
  double k_const_scale = 0.5;  ///< K_c_const = scale * K_c(q0), 0 < scale
  bool use_explicit_K_const = false;
  Matrix6 K_const = Matrix6::Zero();  ///< used when use_explicit_K_const (SPD)

  void Visit(ParamVisitor& v) {
    v("stiffness_mode", mode, "",
      "nominal, constant or literal reading of Table 2 (docs/interpretation.md)");
    v("stiffness", stiffness, "N/m, Nm/rad", "Table 2 K_w read as desired stiffness [x y z r p y]");
    v("damping_ratio", damping_ratio, "", "Table 2 D_xi");
    v("k_const_scale", k_const_scale, "", "K_c_const = scale x K_c(q0), (35)-(36)");
  }
  /// stiffness > 0, 0 < damping ratio <= 5, 0 < k_const_scale <= 10, K_const SPD if used.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// The result of one gain update.
struct ImpedanceGains {
  Matrix6 P = Matrix6::Identity(), Q = Matrix6::Identity();  ///< Lambda = P Q, P = Q^T
  Matrix6 K_c = Matrix6::Zero();                             ///< (7) stiffness
  Matrix6 D_c = Matrix6::Zero();                             ///< (7) damping
  Vector6 K_w = Vector6::Zero();                             ///< natural frequencies [rad/s]
};

// Online change (a scenario's timed event, docs/interpretation.md#gain-change): Retarget fixes
// the new K_w, R (or K_d) at the current Lambda, as Activate does at q0, and the gains move from
// the old to the new ones along a C^1 ramp: K_c = (1 - s) K_c,old(q) + s K_c,new(q), the same
// for D_c (convex: SPD throughout); the terms follow q at the model rate, s every tick. K_c_const
// stays, so V1 of (38) does not jump and the whole change is variable stiffness K_c - K_c_const,
// whose work the tank pays through gamma (35).
class ImpedanceGainScheduler {
 public:
  /// Throws ConfigError for non-positive stiffness / damping ratio / scale or a non-SPD K_const.
  explicit ImpedanceGainScheduler(const ImpedanceGainParams& params);

  /// At activation: fixes K_w, R (nominal mode) and K_c_const from Lambda0 = Lambda(q0) (SPD).
  /// Returns false (and keeps the previous gains) if Lambda0 is not SPD / not finite. Ends a
  /// ramp (the new values hold from here).
  bool Activate(const Matrix6& Lambda0);
  /// Model-rate update from Lambda(q) (SPD). Lambda_sqrt = Lambda^1/2 (symmetric root), passed in
  /// because the caller has the eigen-decomposition already. Allocation-free.
  const ImpedanceGains& Update(const Matrix6& Lambda, const Matrix6& Lambda_sqrt);
  /// Online change to a new desired stiffness and damping ratio, fixed at the current Lambda
  /// and reached over ramp_time [s] (<= 0: at the next Update). A ramp still running ends at
  /// its target first. Returns false (nothing changes) for invalid values or a non-SPD
  /// Lambda. Allocation-free.
  bool Retarget(const Vector6& stiffness, const Vector6& damping_ratio, const Matrix6& Lambda,
                const Matrix6& Lambda_sqrt, double ramp_time);
  /// Advances a ramp by dt (every control tick). Allocation-free.
  void Advance(double dt);
  bool ramping() const { return progress_ < 1.0; }

  const ImpedanceGains& gains() const { return gains_; }
  const Matrix6& K_c_const() const { return K_c_const_; }
  const Matrix6& R() const { return to_.R; }
  const ImpedanceGainParams& params() const { return params_; }

 private:
  /// What fixes the gains of one set of values: R and K_w (nominal, literal) or K_d (constant).
  struct Shape {
    Matrix6 R = Matrix6::Identity();
    Vector6 K_w = Vector6::Zero();
    Vector6 stiffness = Vector6::Zero();
    Vector6 xi = Vector6::Zero();
  };
  bool ShapeAt(const Vector6& stiffness, const Vector6& xi, const Matrix6& Lambda,
               const Matrix6& Lambda_sqrt, Shape* out) const;
  /// (7) for one shape at Lambda(q) into *g (constant mode keeps g's Q if Lambda fails).
  void Compose(const Shape& shape, const Matrix6& Lambda, const Matrix6& Lambda_sqrt,
               ImpedanceGains* g) const;

  ImpedanceGainParams params_;
  void Blend();  // gains_ from from_gains_, to_gains_ at the ramp's progress

  ImpedanceGains gains_, from_gains_, to_gains_;
  Shape from_, to_;
  double progress_ = 1.0, ramp_time_ = 0.0;
  Matrix6 K_c_const_ = Matrix6::Zero();
};

/// Finite, symmetric (1e-9) and positive definite.
bool IsSpd(const Matrix6& A);

/// Double diagonalization (docs/interpretation.md#eq-7): Q with Q^T Q = Lambda,
/// Q^T diag(k_w^2) Q = K; returns false if Lambda or K is not SPD. Allocation-free.
bool DoubleDiagonalize(const Matrix6& Lambda, const Matrix6& K, Matrix6* Q, Vector6* k_w);

/// Symmetric square root and damped inverse of an SPD 6x6 matrix by eigen-decomposition, with
/// the eigenvalues of A clamped to >= floor. Returns true if the clamp was active.
bool SymmetricSqrtAndInverse(const Matrix6& A, double floor, Matrix6* sqrt_A, Matrix6* inv_A);

}  // namespace orbitank
