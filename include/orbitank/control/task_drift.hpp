// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Operational-space Coriolis/centrifugal term of the Cartesian laws (27) and (36): the TCP
// "drift" acceleration x_dd0, i.e. the classical TCP acceleration the rigid model would have for
// zero joint torque, and Phi = -Lambda x_dd0.
//
// Model (no external wrench, gravity excluded, see below): the full floating-base dynamics with the
// shaped motor inertia B_theta = (I + K_T)^-1 B of (13)/(22) on the joint diagonal,
//   (M_s + diag(0_6, B_theta)) v_dot + C_s(q, v) v = [0_6; tau],          (4)/(16)
//   x_dd = J v_dot + J_dot v                                               (18)
// (J: 6 x nv world-aligned frame Jacobian, FrameJacobian(..., kWorld)). Block inversion of the
// left matrix gives J (M')^-1 [0; tau] = J_gen M_sigma^-1 tau exactly (J_gen generalized Jacobian,
// M_sigma (22)), so
//   x_dd = J_gen M_sigma^-1 tau + x_dd0,   x_dd0 := x_dd at tau = 0,
// and with tau = J_gen^T F + N tau_n (13a), J_gen M_sigma^-1 N = 0 (23):
//   F = Lambda_sigma (x_dd - x_dd0)                                        (24)/(26)
// i.e. the Phi terms of (26)/(27) are  -Lambda_c^T Lambda_b^-1 Phi_s1 + Phi_s2 = -Lambda_sigma
// x_dd0. Under P.4 (29) (base held: x_b const, base twist and acceleration zero; law (30)/(36)) the
// same reasoning on the arm alone, M + B_theta and J = J_m, gives (20)'s
//   Phi_s2 = Lambda (J M^-1 C q_dot - J_dot q_dot) = -Lambda x_dd0,   x_dd0 = J_dot q_dot - J M^-1
//   C q_dot.
//
// Momentum: kFloatingBase27 uses the v it is given as it is (base twist included): x_dd0 is then
// exact for any system momentum, the map J_gen M_sigma^-1 needs no momentum assumption. The
// zero-momentum reduction of the paper enters only through the velocity map x_dot = J_gen q_dot;
// to evaluate x_dd0 on the zero-momentum manifold pass v with v_base = -M_b^-1 M_c q_dot.
// kFixedBaseP4_36 ignores the base twist of v (replaced by 0, (29)); the base pose of q is kept.
// Fixed-base models: both laws are the same (M + B_theta, v as given).
//
// Gravity: excluded. x_dd0 is the velocity-product (Coriolis/centrifugal) drift only, as Phi of
// (20) contains C_s only; the model's gravity (a fixed-base ground test) is not part of it, and is
// neither compensated nor doubled here. x_dd0 is zero for v = 0.
//
// Convention of the result: world-aligned [p_dd of the frame origin; omega_dot] (classical
// acceleration), the same as FrameJacobian(..., kWorld) * v_dot + FrameJdotV(..., kWorld).
#include <memory>

#include <Eigen/Cholesky>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/control/cartesian_law.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"

namespace orbitank {

class TaskDrift {
 public:
  /// model: the controller's nominal model (copied: a gravity-free copy is kept); frame: index into
  /// model.frames; shaped_motor_inertia: B_theta = (I + K_T)^-1 B (size njoints, finite, >= 0);
  /// law: which reduction (see the file comment). Throws ConfigError on bad arguments.
  TaskDrift(const Model& model, int frame, ConstRefVectorX shaped_motor_inertia, CartesianLaw law);

  /// Self-contained: x_dd0 at (q, v) (sizes model.nq / model.nv, floating-base coordinates),
  /// runs its own CRBA. Allocation-free. Returns drift().
  const Vector6& Compute(ConstRefVectorX q, ConstRefVectorX v);

  /// The same, reusing the caller's joint-space mass matrix: M_s must be Crba(model, ., q) at the
  /// SAME q (nv x nv, both triangles, WITHOUT B_theta), e.g. the controller's data.M right after
  /// its Crba. Saves the CRBA (about 0.5 us). Nothing else of the caller's Data is read or written.
  /// Allocation-free. Returns drift().
  const Vector6& Compute(ConstRefVectorX q, ConstRefVectorX v, const MatrixX& M_s);

  /// Cheapest path: reuses the task terms the controller already has at the model rate, so no
  /// mass matrix, no factorization and no second kinematics pass is formed here (one
  /// gravity-free RNEA pass + J_dot v + small products). Preconditions, on a Data of the same
  /// model (the one given to the constructor), all at the same configuration q:
  ///  - data: ForwardKinematics(q) done (its joint placements and data.X_WF are used); for
  ///    kFloatingBase27 on a floating model also ComputeReducedDynamics (data.llt_Mb,
  ///    data.Mbinv_Mc are read);
  ///  - J_full: FrameJacobian(model, data, frame, kWorld, .), 6 x nv;
  ///  - JMinv: J_task M_task^-1 (6 x n) of the law, with the shaped motor inertia included:
  ///    J_gen M_sigma^-1 (22) for (27), J_m (M + B_theta)^-1 for (36)/P.4 (or a fixed base).
  ///    The B_theta given to the constructor is NOT used on this path (it is inside JMinv).
  /// Writes data.nle, the body twists / accelerations and data.v_last (the velocity-product pass);
  /// poses, M and the reduced terms are untouched. Allocation-free. Returns drift(); ok() false
  /// (drift zero) if not finite.
  ///   (27):  x_dd0 = J_dot v - J_b M_b^-1 b_b - J_gen M_sigma^-1 (b_m - M_c^T M_b^-1 b_b)
  ///   (36):  x_dd0 = J_dot q_dot - J_m (M + B_theta)^-1 b_m,     b = C_s v (16)
  const Vector6& Compute(Data& data, ConstRefVectorX v, const Matrix6X& J_full,
                         const Matrix6X& JMinv);

  /// x_dd0 of the last Compute (zero if it was not finite or the inertia was not positive
  /// definite; then ok() is false).
  const Vector6& drift() const { return xdd0_; }
  /// The generalized acceleration at tau = 0 of the last Compute (nv; base rows zero under P.4;
  /// all zero after the factor-reusing Compute, which does not form it).
  const VectorX& drift_velocity_derivative() const { return vdot0_; }
  /// Phi = -Lambda x_dd0 for the task inertia in use (Lambda_sigma (24) for (27), Lambda (30) for
  /// (36), possibly the singularity-robust one): the term added to F_c in (27)/(36).
  Vector6 Phi(const Matrix6& Lambda) const { return -(Lambda * xdd0_); }
  bool ok() const { return ok_; }
  CartesianLaw law() const { return law_; }
  int frame() const { return frame_; }

 private:
  const Vector6& Finish(ConstRefVectorX q, ConstRefVectorX v, const MatrixX& M_s);
  /// v_eff (base twist zeroed under P.4), C_s v_eff without gravity -> data.nle at the
  /// placements of data's last kinematics pass, and J_dot v_eff in world axes.
  Vector6 BiasAndJdotV(Data& data, ConstRefVectorX v);

  Model model_;  ///< gravity-free copy of the nominal model
  int frame_;
  int n_;
  CartesianLaw law_;
  std::unique_ptr<const CartesianLawModel> law_model_;  ///< the law's reduction (cartesian_law.hpp)
  int held_;  ///< velocity rows the law holds at zero (the base under P.4)
  Data data_;
  VectorX b_theta_;
  VectorX v_eff_;  ///< v with the base twist zeroed under P.4
  Matrix6X J_;     ///< 6 x nv world-aligned TCP Jacobian
  VectorX tmp_n_;
  MatrixX M_eff_;  ///< M_s + diag(0, B_theta) (27) or M + B_theta (P.4)
  Eigen::LLT<MatrixX> llt_;
  VectorX rhs_;
  VectorX vdot0_;
  Vector6 xdd0_ = Vector6::Zero();
  bool ok_ = true;
};

}  // namespace orbitank
