#include "orbitank/control/cartesian_impedance_controller.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/interface/controller.hpp"

namespace orbitank {

CartesianImpedanceController::CartesianImpedanceController(const Model& model, int frame,
                                                           ConstRefVectorX shaped_motor_inertia,
                                                           const CartesianImpedanceParams& params,
                                                           ConstRefVectorX q_reference)
    : model_(model),
      frame_(frame),
      n_(model.njoints),
      params_(params),
      law_(MakeCartesianLaw(params.law, model)),
      data_(model),
      b_theta_(shaped_motor_inertia),
      gains_(params.gains),
      tank_(params.tank),
      nullspace_(model.njoints, params.nullspace),
      drift_(model, frame, shaped_motor_inertia, params.law) {
  ORBITANK_THROW_UNLESS(frame >= 0 && frame < static_cast<int>(model.frames.size()),
                        "Cartesian impedance: TCP frame index ", frame, " out of range (model '",
                        model.name, "' has ", model.frames.size(), " frames)");
  ORBITANK_THROW_UNLESS(shaped_motor_inertia.size() == n_,
                        "Cartesian impedance: shaped motor inertia has size ",
                        shaped_motor_inertia.size(), ", expected ", n_);
  params.Validate(ParamPath("Cartesian impedance"), {n_});
  J_full_.setZero(6, model.nv);
  J_.setZero(6, n_);
  JMinv_.setZero(6, n_);
  scratch_.setZero(6, n_);
  M_ = MatrixX::Identity(n_, n_);
  N_ = MatrixX::Identity(n_, n_);
  MinvJt_.setZero(n_, 6);
  llt_.compute(M_);  // sizes the factor (copying a default-sized LLT would read its unset info)
  q_ = model.Neutral();
  v_.setZero(model.nv);
  tau_n_.setZero(n_);
  tau_null_.setZero(n_);
  deflection_rate_.setZero(n_);
  masked_.setConstant(n_, false);  // before the first task model
  ORBITANK_THROW_UNLESS(q_reference.size() == model.nq, "Cartesian impedance: reference pose has ",
                        q_reference.size(), " coordinates, expected ", model.nq);
  UpdateKinematics(q_reference, v_);
  ORBITANK_THROW_UNLESS(UpdateTaskModel(),
                        "Cartesian impedance: the task model at the reference "
                        "pose is not finite or not positive definite");
  Matrix6 Linv;
  Linv.noalias() = J_.lazyProduct(MinvJt_);
  inertia_.Configure(Linv, params.singularity_floor);
  q_ = model.Neutral();
}

void CartesianImpedanceController::UpdateKinematics(ConstRefVectorX q, ConstRefVectorX v) {
  q_ = q;
  v_ = v;
  ForwardKinematics(model_, data_, q_);
  FrameJacobian(model_, data_, frame_, ReferenceFrame::kWorld, J_full_);
  state_.X_WT = data_.X_WF[frame_];
  state_.V_T.noalias() = J_full_ * v_;  // TCP twist from the full measured state
}

bool CartesianImpedanceController::UpdateTaskModel() {
  Crba(model_, data_, q_);
  law_->TaskModel(model_, data_, J_full_, b_theta_, M_, J_);  // (22)/(27) or (30)/(36)
  for (int j = 0; j < n_; ++j) {
    if (!masked_[j]) continue;  // a joint held at rest: the task model of the others
    const double m_jj = M_(j, j);
    M_.row(j).setZero();
    M_.col(j).setZero();
    M_(j, j) = m_jj;
    J_.col(j).setZero();
  }
  if (!M_.allFinite() || !J_.allFinite()) return false;
  llt_.compute(M_);
  if (llt_.info() != Eigen::Success) return false;
  // M^-1 J^T by two triangular solves (no explicit inverse).
  MinvJt_ = J_.transpose();
  llt_.solveInPlace(MinvJt_);
  JMinv_ = MinvJt_.transpose();
  return true;
}

bool CartesianImpedanceController::UpdateModel() {
  if (!UpdateTaskModel()) return ModelFailed();
  if (params_.coriolis_feedforward) {
    // (20)/(27)/(36) Phi = -Lambda x_dd0 (x_dd0: TCP drift at zero torque, task_drift.hpp).
    drift_.Compute(data_, v_, J_full_, JMinv_);
    if (!drift_.ok()) return ModelFailed();
  }
  if (!UpdateTaskInertia()) return ModelFailed();
  if (params_.coriolis_feedforward) {
    Phi_.noalias() = -(Lambda_ * drift_.drift());
    tank_.InertiaUpdated(Lambda_);  // (34): the port books 1/2 e_d^T Lambda_dot e_d
  }
  // (23) dynamically consistent null-space projector. With a failed drive the remaining joints
  // may be no more than the task's 6: then there is no null space, and (23) with a
  // singularity-damped Lambda is not a projector - the posture torque leaked into the task and
  // held the TCP tens of mm off its goal (docs/results.md#joint-lock-study).
  ComputeNullspaceProjector(J_, JMinv_, Lambda_, N_, scratch_);
  if (n_ - masked_.count() <= 6) N_.setZero();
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

const MatrixX& CartesianImpedanceController::PlantJointInertia() {
  // (22) from the mass matrix of the last UpdateTaskModel; law (27)'s task model formed it
  // there already (FloatingBaseLaw::TaskModel, the same inputs), so it is reused.
  if (law_->law() != CartesianLaw::kFloatingBase27)
    ComputeReducedDynamics(model_, data_, J_full_, b_theta_, /*compute_lambda=*/false);
  return data_.M_sigma;
}

bool CartesianImpedanceController::UpdateTaskInertia() {
  // (24) Lambda = (J M^-1 J^T)^-1, singularity robust (task_inertia.hpp).
  Matrix6 Linv;
  Linv.noalias() = J_.lazyProduct(MinvJt_);
  if (!inertia_.Compute(Linv)) return false;
  state_.eigen_sweeps = inertia_.sweeps();
  state_.lambda_inv_min = inertia_.lambda_inv_min();
  state_.singularity_measure = inertia_.measure();
  state_.singular = inertia_.singular();
  Lambda_ = inertia_.Lambda();
  Lambda_sqrt_ = inertia_.LambdaSqrt();
  state_.Lambda = Lambda_;
  return true;
}

bool CartesianImpedanceController::ModelFailed() {
  state_.model_ok = false;
  inertia_.Reset();
  return false;
}

bool CartesianImpedanceController::Activate(bool keep_tank) {
  if (!UpdateModel()) return false;
  if (!gains_.Activate(Lambda_)) return false;
  UpdateModel();  // gains with the fixed R / K_c_const
  tank_.Reset(Lambda_, keep_tank);
  nullspace_.Reset(q_.tail(n_));
  state_.F_c.setZero();
  return true;
}

Vector6 CartesianImpedanceController::FeedForward(const CartesianReference& ref) const {
  Vector6 F_ff = Vector6::Zero();
  if (params_.acceleration_feedforward) F_ff.noalias() = Lambda_ * ref.A_D;  // Lambda x_dd_d
  if (params_.coriolis_feedforward) F_ff += Phi_;  // + Phi of (27)/(36), held at the model rate
  return F_ff;
}

Vector6 CartesianImpedanceController::OutputScale(const Vector6& F) {
  // Bounded output: scale force and moment parts (direction preserving).
  const double fn = F.head<3>().norm(), mn = F.tail<3>().norm();
  const double sf = fn > params_.max_force ? params_.max_force / fn : 1.0;
  const double sm = mn > params_.max_moment ? params_.max_moment / mn : 1.0;
  state_.wrench_clamped = sf < 1.0 || sm < 1.0;
  Vector6 scale;
  scale << sf, sf, sf, sm, sm, sm;
  return scale;
}

std::uint32_t CartesianImpedanceController::Compute(const CartesianReference& ref,
                                                    ConstRefVectorX q_joints, ConstRefVectorX dq,
                                                    double dt, RefVectorX tau_d) {
  std::uint32_t status = kControlOk;
  CartesianImpedanceState& s = state_;
  gains_.Advance(dt);  // online gain changes ramp per tick (applied at the model rate)
  nullspace_.Advance(dt);
  s.error = ComputePoseError(s.X_WT, ref.X_WD);  // (5) e_x
  s.e_dot = s.V_T - ref.V_D;                     // e_dot (twist error)
  const ImpedanceGains& g = gains_.gains();
  const Matrix6& K_const = gains_.K_c_const();
  const Vector6& e = s.error.e;

  // Forces of the law (36)/(27), twist-space wrenches.
  const Vector6 F_spring = -PoseErrorWrench(s.error, K_const * e);  // -A^T K_c_const e_x
  s.F_var = -PoseErrorWrench(s.error, (g.K_c - K_const) * e);       // w x_t of (35)
  const Vector6 F_damp = -g.D_c * s.e_dot;                          // -D_c e_dot
  const Vector6 F_ff = FeedForward(ref);
  const double U = 0.5 * e.dot(K_const * e);
  // The torque J^T F acts on the motors (11): the tank books the law's work at the motor rate,
  // J (q_hat_dot + deflection rate) - V_D (interpretation.md#tank-port-rate).
  Vector6 e_port = s.e_dot;
  e_port.noalias() += J_ * deflection_rate_;
  const TankPortSample port{s.X_WT, ref.X_WD, ref.V_D, s.e_dot, U, e_port};
  const double gamma = tank_.Gamma(port, s.F_var, dt, &status);  // valve (1 without tank)
  Vector6 F = F_ff + F_damp + F_spring + gamma * s.F_var;
  const Vector6 scale = OutputScale(F);
  if (s.wrench_clamped) status |= kControlSaturated;
  F = F.cwiseProduct(scale);
  s.F_c = F;
  s.F_ff = F_ff.cwiseProduct(scale);
  tank_.Report(port, F_damp, s.F_var, F_spring, gamma, scale);
  s.V1_kinetic = 0.5 * s.e_dot.dot(Lambda_ * s.e_dot);
  s.V1_potential = U;
  s.power_applied = s.e_dot.dot(F);
  if (s.singular) status |= kControlSingular;

  // (13a) tau_d = J^T F_c + N tau_n, (14) tau_n.
  nullspace_.Compute(q_joints, dq, tau_n_);
  tau_null_.noalias() = N_ * tau_n_;
  tau_d.noalias() = J_.transpose() * F;
  tau_d += tau_null_;
  for (int j = 0; j < n_; ++j) {
    if (masked_[j]) tau_d[j] = tau_null_[j] = 0.0;
  }
  return status;
}

}  // namespace orbitank
