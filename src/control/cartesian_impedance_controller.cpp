#include "orbitank/control/cartesian_impedance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {

CartesianImpedanceController::CartesianImpedanceController(const Model& model, int frame,
                                                           ConstRefVectorX shaped_motor_inertia,
                                                           const CartesianImpedanceParams& params)
    : model_(model),
      frame_(frame),
      n_(model.njoints),
      params_(params),
      data_(model),
      b_theta_(shaped_motor_inertia),
      gains_(params.gains),
      tank_(params.tank),
      nullspace_(model.njoints, params.nullspace),
      drift_(model, frame, shaped_motor_inertia, params.law) {
  ORBITANK_THROW_UNLESS(frame >= 0 && frame < static_cast<int>(model.frames.size()),
                        "Cartesian impedance: TCP frame index ", frame, " out of range (model '",
                        model.name, "' has ", model.frames.size(), " frames)");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.size() == n_, "Cartesian impedance: shaped motor inertia has size ",
                        shaped_motor_inertia.size(), ", expected ", n_);
  ORBITANK_THROW_UNLESS(std::isfinite(params.lambda_inv_floor) && params.lambda_inv_floor > 0.0,
                        "Cartesian impedance: lambda_inv_floor must be > 0");
  ORBITANK_THROW_UNLESS(std::isfinite(params.max_force) && params.max_force > 0.0,
                        "Cartesian impedance: max_force must be > 0");
  ORBITANK_THROW_UNLESS(std::isfinite(params.max_moment) && params.max_moment > 0.0,
                        "Cartesian impedance: max_moment must be > 0");
  J_full_.setZero(6, model.nv);
  J_.setZero(6, n_);
  JMinv_.setZero(6, n_);
  M_ = MatrixX::Identity(n_, n_);
  MinvJt_.setZero(n_, 6);
  N_ = MatrixX::Identity(n_, n_);
  llt_.compute(M_);  // sizes the factor (copying a default-sized LLT would read its unset info)
  Lambda_.setIdentity();
  Lambda_sqrt_.setIdentity();
  Lambda_prev_.setIdentity();
  q_ = model.Neutral();
  v_.setZero(model.nv);
  tau_n_.setZero(n_);
  tmp_n_.setZero(n_);
  scratch_.setZero(6, n_);
}

void CartesianImpedanceController::UpdateKinematics(ConstRefVectorX q, ConstRefVectorX v) {
  q_ = q;
  v_ = v;
  ForwardKinematics(model_, data_, q_);
  FrameJacobian(model_, data_, frame_, ReferenceFrame::kWorld, J_full_);
  state_.X_WT = data_.X_WF[frame_];
  state_.V_T.noalias() = J_full_ * v_;  // TCP twist from the full measured state
}

bool CartesianImpedanceController::UpdateModel() {
  Crba(model_, data_, q_);
  if (model_.floating() && params_.law == CartesianLaw::kFloatingBase27) {
    // (22) M_sigma with the shaped motor inertia, generalized Jacobian (zero momentum); (24) is
    // formed below with the singularity floor, so the reduction skips its own Lambda_sigma.
    ComputeReducedDynamics(model_, data_, J_full_, b_theta_, /*compute_lambda=*/false);
    M_ = data_.M_sigma;
    J_ = data_.J_gen;
  } else {
    // P.4 (29)/(30): base treated as fixed -> arm block of M plus (I+K_T)^-1 B (13).
    M_ = data_.M.bottomRightCorner(n_, n_);
    M_.diagonal() += b_theta_;
    J_ = J_full_.rightCols(n_);
  }
  if (!M_.allFinite() || !J_.allFinite()) return ModelFailed();
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success) return ModelFailed();
  // M^-1 J^T by two triangular solves (no explicit inverse).
  MinvJt_ = J_.transpose();
  llt_.solveInPlace(MinvJt_);
  JMinv_ = MinvJt_.transpose();
  if (params_.coriolis_feedforward) {
    // (20)/(27)/(36) Phi = -Lambda x_dd0 (x_dd0: TCP drift at zero torque, task_drift.hpp).
    drift_.Compute(data_, v_, J_full_, JMinv_);
    if (!drift_.ok()) return ModelFailed();
  }
  // (24) Lambda = (J M^-1 J^T)^-1, singularity robust: eigenvalues of J M^-1 J^T >= floor.
  Matrix6 Linv;
  Linv.noalias() = J_.lazyProduct(MinvJt_);
  if (!eig_.Compute(Linv)) return ModelFailed();
  state_.eigen_sweeps = eig_.last_sweeps();
  Vector6 mu = eig_.eigenvalues();
  state_.lambda_inv_min = mu.minCoeff();
  state_.singular = state_.lambda_inv_min < params_.lambda_inv_floor;
  mu = mu.cwiseMax(params_.lambda_inv_floor);
  const Matrix6& V = eig_.eigenvectors();
  Lambda_prev_ = Lambda_;
  Lambda_.noalias() = V * mu.cwiseInverse().asDiagonal() * V.transpose();
  Lambda_sqrt_.noalias() = V * mu.cwiseSqrt().cwiseInverse().asDiagonal() * V.transpose();
  state_.Lambda = Lambda_;
  if (params_.coriolis_feedforward) Phi_.noalias() = -(Lambda_ * drift_.drift());
  lambda_updated_ = true;
  // (23) dynamically consistent null-space projector.
  ComputeNullspaceProjector(J_, JMinv_, Lambda_, N_, scratch_);
  // (7) gains at the model rate.
  gains_.Update(Lambda_, Lambda_sqrt_);
  // Is K_c_const still a lower bound (K_c - K_c_const PSD)? A Cholesky answers in ~50 ns; the
  // smallest eigenvalue of the difference is left to whoever logs it.
  const Matrix6 dK = gains_.gains().K_c - gains_.K_c_const();
  kconst_llt_.compute(dK);
  state_.kconst_below_kc = kconst_llt_.info() == Eigen::Success;
  state_.model_ok = true;
  return true;
}

bool CartesianImpedanceController::ModelFailed() {
  state_.model_ok = false;
  eig_.Reset();
  return false;
}

bool CartesianImpedanceController::Activate() {
  if (!UpdateModel()) return false;
  if (!gains_.Activate(Lambda_)) return false;
  UpdateModel();  // gains with the fixed R / K_c_const
  tank_.Reset();
  have_prev_ = false;
  p_other_prev_ = 0.0;
  Lambda_prev_ = Lambda_;
  lambda_updated_ = false;
  nullspace_.Reset(q_.tail(n_));
  state_.F_c.setZero();
  return true;
}

std::uint32_t CartesianImpedanceController::Compute(const CartesianReference& ref,
                                                    ConstRefVectorX q_joints, ConstRefVectorX dq,
                                                    double dt, RefVectorX tau_d) {
  std::uint32_t status = kControlOk;
  CartesianImpedanceState& s = state_;
  s.error = ComputePoseError(s.X_WT, ref.X_WD);         // (5) e_x
  s.e_dot = s.V_T - ref.V_D;                            // e_dot (twist error)
  const ImpedanceGains& g = gains_.gains();
  const Matrix6& K_const = gains_.K_c_const();
  const Vector6& e = s.error.e;

  // Forces of the law (36)/(27), twist-space wrenches.
  const Vector6 F_spring = -PoseErrorWrench(s.error, K_const * e);        // -A^T K_c_const e_x
  s.F_var = -PoseErrorWrench(s.error, (g.K_c - K_const) * e);             // w x_t of (35)
  const Vector6 F_damp = -g.D_c * s.e_dot;                                // -D_c e_dot
  Vector6 F_ff = Vector6::Zero();
  if (params_.acceleration_feedforward) F_ff.noalias() = Lambda_ * ref.A_D;  // Lambda x_dd_d
  if (params_.coriolis_feedforward) F_ff += Phi_;  // + Phi of (27)/(36), held at the model rate

  // Tank bookkeeping of the last tick: the work of the forces held over it, evaluated with the
  // measured displacement (exact for a zero-order hold), incl. the sampled-spring leak of the
  // K_c_const spring (section 5.4: "with the actually applied force").
  // A jump of the reference (a step command) is not motion through the port: the energy it puts
  // into the spring belongs to the reference, not to the controller, so the bookkeeping is
  // re-based at the new reference instead of charging that jump to the tank. A jump is reference
  // displacement that the reference's own twist does not explain (smooth trajectories differ
  // from it by O(a dt^2), nanometres at 4 kHz).
  bool reference_jump = false;
  if (have_prev_) {
    Vector6 dXd;
    dXd.head<3>() = ref.X_WD.translation() - Xd_prev_.translation();
    const Eigen::AngleAxisd ad_ref(Matrix3(ref.X_WD.linear() * Xd_prev_.linear().transpose()));
    dXd.tail<3>() = ad_ref.angle() * ad_ref.axis();
    reference_jump = (dXd - 0.5 * dt * (ref.V_D + Vd_prev_)).norm() > kReferenceJumpTolerance;
  }
  if (have_prev_ && !reference_jump && params_.tank.enabled) {
    Vector6 dX;
    dX.head<3>() = (s.X_WT.translation() - X_prev_.translation()) -
                   (ref.X_WD.translation() - Xd_prev_.translation());
    const Eigen::AngleAxisd aa(Matrix3(s.X_WT.linear() * X_prev_.linear().transpose()));
    const Eigen::AngleAxisd ad(Matrix3(ref.X_WD.linear() * Xd_prev_.linear().transpose()));
    dX.tail<3>() = aa.angle() * aa.axis() - ad.angle() * ad.axis();
    const double U_now = 0.5 * e.dot(K_const * e);
    s.p_diss = -F_damp_prev_.dot(dX) / dt;
    s.p_out = ((F_var_prev_ + F_const_prev_).dot(dX) + (U_now - U_prev_)) / dt;
    if (params_.coriolis_feedforward && lambda_updated_) {
      // With Phi cancelled, V1's kinetic term 1/2 e_d^T Lambda e_d is no longer balanced by the
      // plant's own Coriolis power: its change through Lambda is the 1/2 e_d^T Lambda_dot e_d of
      // (34) (D_var = D_c - Lambda_dot/2). Lambda is held between model updates, so that change
      // is the jump at the update, booked exactly here.
      s.p_out += 0.5 * s.e_dot.dot((Lambda_ - Lambda_prev_) * s.e_dot) / dt;
    }
    // Reserve for the next valve decision: what was booked beyond the variable force's work.
    p_other_prev_ = s.p_out - F_var_prev_.dot(dX) / dt;
    const double deficit_before = tank_.deficit();
    tank_.Integrate(s.p_diss, s.p_out, dt);
    if (tank_.deficit() > deficit_before) status |= kControlTankDeficit;
  }

  const double p_var = s.e_dot.dot(s.F_var);
  const double gamma = tank_.Gamma(p_var, dt, p_other_prev_);  // valve (1 without tank)
  Vector6 F = F_ff + F_damp + F_spring + gamma * s.F_var;

  // Bounded output: scale force and moment parts (direction preserving).
  const double fn = F.head<3>().norm(), mn = F.tail<3>().norm();
  const double sf = fn > params_.max_force ? params_.max_force / fn : 1.0;
  const double sm = mn > params_.max_moment ? params_.max_moment / mn : 1.0;
  s.wrench_clamped = sf < 1.0 || sm < 1.0;
  if (s.wrench_clamped) status |= kControlSaturated;
  Vector6 scale;
  scale << sf, sf, sf, sm, sm, sm;
  F = F.cwiseProduct(scale);
  s.F_c = F;
  if (params_.tank.enabled) {
    tank_.set_last_gamma(gamma);
    if (gamma < 1.0) status |= kControlTankEmpty;
  }
  // Held until the next tick: the applied parts (the feed-forward Lambda x_dd_d is not counted).
  F_damp_prev_ = scale.cwiseProduct(F_damp);
  F_var_prev_ = scale.cwiseProduct(gamma * s.F_var);
  F_const_prev_ = scale.cwiseProduct(F_spring);
  U_prev_ = 0.5 * e.dot(K_const * e);
  X_prev_ = s.X_WT;
  Xd_prev_ = ref.X_WD;
  Vd_prev_ = ref.V_D;
  have_prev_ = true;
  lambda_updated_ = false;
  s.V1_kinetic = 0.5 * s.e_dot.dot(Lambda_ * s.e_dot);
  s.V1_potential = 0.5 * e.dot(K_const * e);
  s.power_applied = s.e_dot.dot(F);
  if (s.singular) status |= kControlSingular;

  // (13a) tau_d = J^T F_c + N tau_n, (14) tau_n.
  nullspace_.Compute(q_joints, dq, tau_n_);
  tau_d.noalias() = J_.transpose() * F;
  tau_d.noalias() += N_ * tau_n_;
  return status;
}

}  // namespace orbitank
