#include "orbitank/control/control_cascade.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/control/smooth_step.hpp"

namespace orbitank {
namespace {

int ResolveFrame(const Robot& robot, const std::string& name) {
  if (name.empty()) {
    ORBITANK_THROW_UNLESS(robot.model.tcp_frame >= 0, "control cascade: robot '", robot.name,
                          "' defines no TCP frame");
    return robot.model.tcp_frame;
  }
  const int f = robot.model.FrameIndex(name);
  ORBITANK_THROW_UNLESS(f >= 0, "control cascade: unknown TCP frame '", name, "' in robot '",
                        robot.name, "'");
  return f;
}

VectorX DriveVector(const Robot& r, double JointDrive::*field) {
  VectorX v(static_cast<int>(r.drives.size()));
  for (std::size_t j = 0; j < r.drives.size(); ++j) v[static_cast<int>(j)] = r.drives[j].*field;
  return v;
}

VectorX Stiction(const Robot& r) {
  VectorX v(static_cast<int>(r.drives.size()));
  for (std::size_t j = 0; j < r.drives.size(); ++j) {
    v[static_cast<int>(j)] =
        1.5 * std::max(r.drives[j].friction.stiction, r.drives[j].friction.coulomb);
  }
  return v;
}

const Robot& CheckedRobot(const Robot& robot) {
  ORBITANK_THROW_UNLESS(robot.model.njoints > 0, "control cascade: robot '", robot.name,
                        "' has no joints");
  ORBITANK_THROW_UNLESS(static_cast<int>(robot.drives.size()) == robot.model.njoints,
                        "control cascade: robot '", robot.name, "' has ", robot.drives.size(),
                        " drives for ", robot.model.njoints, " joints");
  for (std::size_t j = 0; j < robot.drives.size(); ++j) {
    ORBITANK_THROW_UNLESS(
        robot.drives[j].stiffness > 0.0 && std::isfinite(robot.drives[j].stiffness),
        "control cascade: drive ", j, " stiffness must be > 0");
    ORBITANK_THROW_UNLESS(
        robot.drives[j].motor_inertia > 0.0 && std::isfinite(robot.drives[j].motor_inertia),
        "control cascade: drive ", j, " motor inertia must be > 0");
  }
  return robot;
}

VectorX Or(const VectorX& a, const VectorX& fallback, int n, const char* what) {
  const VectorX& v = a.size() ? a : fallback;
  ORBITANK_THROW_UNLESS(v.size() == n, "control cascade: ", what, " has size ", v.size(),
                        ", expected ", n);
  ORBITANK_THROW_UNLESS(v.allFinite() && (v.array() > 0.0).all(), "control cascade: ", what,
                        " must be finite and > 0");
  return v;
}

// 1/K of the link estimate q_hat = theta - K^-1 tau; 0 on a joint without torque feedback
// (k_T = k_S = 0): the outer loops then see it through the motor angle only, since fed back through
// theta - K^-1 tau that mode (the wrist's 510 Hz) is pumped by their link damping
// (docs/interpretation.md, "Delay").
VectorX LinkEstimateKInv(const Robot& r, const JointTorqueControllerParams& torque) {
  VectorX k_inv = DriveVector(r, &JointDrive::stiffness).cwiseInverse();
  for (int j = 0; j < k_inv.size() && j < torque.k_T.size() && j < torque.k_S.size(); ++j) {
    if (torque.k_T[j] == 0.0 && torque.k_S[j] == 0.0) k_inv[j] = 0.0;
  }
  return k_inv;
}

}  // namespace

ControlCascade::ControlCascade(const Robot& robot, const CascadeParams& params)
    : robot_(CheckedRobot(robot)),
      params_(params),
      n_(robot.model.njoints),
      torque_(n_, params.torque),
      friction_(DriveVector(robot_, &JointDrive::motor_inertia), Stiction(robot_), params.friction),
      position_(n_,
                robot_.model.effort_limit.size() == n_ ? robot_.model.effort_limit
                                                       : VectorX::Constant(n_, 100.0),
                LinkEstimateKInv(robot_, params.torque), params.torque.k_T, params.position),
      gravity_(robot_.model),
      supervisor_(n_, robot_.model.q_lower, robot_.model.q_upper,
                  2.0 * (robot_.model.effort_limit.size() == n_ ? robot_.model.effort_limit
                                                                : VectorX::Constant(n_, 1e9)),
                  DriveVector(robot_, &JointDrive::motor_inertia), Stiction(robot_) / 1.2,
                  params.supervisor) {
  params.Validate(ParamPath("control cascade"), {n_});
  supervisor_.SetFrictionCompensated(params.friction.enabled);
  const int frame = ResolveFrame(robot_, params.tcp_frame);
  K_inv_ = LinkEstimateKInv(robot_, params.torque);
  b_theta_ = DriveVector(robot_, &JointDrive::motor_inertia)
                 .cwiseQuotient((VectorX::Ones(n_) + params.torque.k_T));  // (I + K_T)^-1 B, (13)
  u_max_ = Or(params.max_motor_torque, DriveVector(robot_, &JointDrive::max_motor_torque), n_,
              "max_motor_torque");
  du_max_ = Or(params.max_torque_rate, DriveVector(robot_, &JointDrive::max_torque_rate), n_,
               "max_torque_rate");
  VectorX effort = robot_.model.effort_limit.size() == n_ ? robot_.model.effort_limit
                                                          : VectorX::Constant(n_, 1e9);
  tau_d_max_ = Or(params.max_link_torque, effort, n_, "max_link_torque");
  VectorX soft = DriveVector(robot_, &JointDrive::soft_velocity_limit);
  ik_ = std::make_unique<InverseKinematics>(robot_.model, soft, params.ik);
  impedance_ = std::make_unique<CartesianImpedanceController>(
      robot_.model, frame, b_theta_, params.impedance, robot_.HomeConfiguration());
  mode_ = prev_mode_ = params.initial_mode;

  const Model& model = robot_.model;
  q_full_ = model.Neutral();
  v_full_.setZero(model.nv);
  for (VectorX* v :
       {&q_hat_,         &dq_hat_,        &deflection_rate_, &theta_,      &dtheta_,     &ddq_d_,
        &dq_ik_prev_,    &tau_ff_pos_,    &tau_d_pos_,       &tau_d_imp_,  &tau_d_,      &u_,
        &u_c_,           &u_prev_,        &kd_term_,         &q_d_,        &dq_d_,       &tau_ff_,
        &posture_,       &diag_.q_hat,    &diag_.dq_hat,     &diag_.q_ref, &diag_.tau_d, &diag_.u,
        &diag_.tau_null, &diag_.tau_f_hat}) {
    v->setZero(n_);
  }
  tau_d_imp_held_.setZero(n_);
  saturated_.setConstant(n_, false);
  integrator_hold_.setConstant(n_, false);
  observer_hold_.setConstant(n_, false);
  ik_active_.setConstant(n_, true);
  diag_.mode = mode_;
  FillTankDiagnostics(false);  // the tank holds T(0) from the start, before any activation
  RequireStablePositionDesign();
}

ControlCascade::~ControlCascade() = default;

bool ControlCascade::MeasurementFinite(const Measurement& m) const {
  if (m.theta.size() != n_ || m.dtheta.size() != n_ || m.tau.size() != n_ || m.dtau.size() != n_) {
    return false;
  }
  return m.theta.allFinite() && m.dtheta.allFinite() && m.tau.allFinite() && m.dtau.allFinite() &&
         m.X_WB.matrix().allFinite() && m.V_B.allFinite();
}

void ControlCascade::ComputeLinkEstimate(const Measurement& m) {
  if (params_.link_estimate == LinkEstimate::kDeflectionCorrected) {
    q_hat_ = m.theta -
             K_inv_.cwiseProduct(m.tau);  // interpretation.md#sensors: q_hat = theta - K^-1 tau
    dq_hat_ = m.dtheta - K_inv_.cwiseProduct(m.dtau);
  } else {
    q_hat_ = m.theta;
    dq_hat_ = m.dtheta;
  }
  theta_ = m.theta;
  dtheta_ = m.dtheta;
  deflection_rate_ = dtheta_ - dq_hat_;
  const Model& model = robot_.model;
  if (model.floating()) {
    q_full_.head<3>() = m.X_WB.translation();
    q_full_.segment<4>(3) = Quaternion(m.X_WB.linear()).normalized().coeffs();  // x y z w
    v_full_.head<6>() = m.V_B;
  }
  q_full_.segment(model.joint_q_offset(), n_) = q_hat_;
  v_full_.segment(model.joint_v_offset(), n_) = dq_hat_;
}

void ControlCascade::Activate(const Measurement& raw) {
  active_ = true;
  supervisor_.Reset();
  fail_generation_ = 0;
  impedance_->SetJointMask(supervisor_.failed());
  ik_active_ = !supervisor_.failed();
  ik_->SetActiveJoints(ik_active_);
  if (!supervisor_.Check(raw, 0.0)) {
    need_reactivate_ = true;
    return;
  }
  ActivateFrom(supervisor_.clean());
}

void ControlCascade::ActivateFrom(const Measurement& m) {
  active_ = true;
  if (!MeasurementFinite(m)) {
    need_reactivate_ = true;
    return;
  }
  ComputeLinkEstimate(m);
  impedance_->UpdateKinematics(q_full_, v_full_);
  gravity_.Update(q_full_);
  // A re-activation after a safe hold keeps the tank: a refill would be energy from nowhere.
  if (!impedance_->Activate(tank_live_)) {
    need_reactivate_ = true;
    return;
  }
  tank_live_ = true;
  need_reactivate_ = false;
  DesignPosition();  // at the actual configuration; a joint that fails keeps its home gains
  position_.Reset();
  if (!joint_ref_set_) {
    q_d_ = q_hat_;
    dq_d_.setZero();
    tau_ff_.setZero();
  }
  if (!cart_ref_set_) {
    cart_ref_.X_WD = impedance_->state().X_WT;
    cart_ref_.V_D.setZero();
    cart_ref_.A_D.setZero();
  }
  if (posture_set_) impedance_->nullspace().SetPosture(posture_);
  ik_->Reset(q_hat_);
  torque_.Reset(m.tau);
  friction_.Reset(m.theta, m.dtheta);
  blend_ = reconfigure_blend_ = 1.0;
  prev_mode_ = mode_;
  tick_ = 0;
  first_tick_ = true;
  tau_d_ = m.tau;
  if (mode_ == ControlMode::kPosition) EnterPosition();
  u_ = m.tau;
  FillDiagnostics(m, mode_ == ControlMode::kPosition ? 1.0 : 0.0, true, false);
  diag_.status = kControlOk;
}

void ControlCascade::EnterImpedance() {
  // Activation of the impedance law at the current configuration (interpretation.md#table-2: gains
  // fixed at q0).
  impedance_->Activate();
  if (posture_set_) impedance_->nullspace().SetPosture(posture_);
}

void ControlCascade::SetMode(ControlMode mode) {
  if (mode == mode_) return;
  prev_mode_ = mode_;
  mode_ = mode;
  blend_ = params_.mode_blend_time > 0.0 ? 0.0 : 1.0;
  if (!active_ || need_reactivate_) return;
  if (mode == ControlMode::kPosition) {
    EnterPosition();
  } else {
    EnterImpedance();
  }
}

void ControlCascade::SetCartesianReference(const CartesianReference& ref) {
  cart_ref_ = ref;
  cart_ref_set_ = true;
  if (!cartesian_target_ && mode_ == ControlMode::kPosition && active_) {
    ik_->Reset(q_hat_);
    have_dq_ik_prev_ = false;
  }
  cartesian_target_ = true;
}

void ControlCascade::SetJointReference(ConstRefVectorX q, ConstRefVectorX dq,
                                       ConstRefVectorX tau_ff) {
  ORBITANK_THROW_UNLESS(q.size() == n_, "control cascade: joint reference q has size ", q.size(),
                        ", expected ", n_);
  ORBITANK_THROW_UNLESS(dq.size() == 0 || dq.size() == n_,
                        "control cascade: joint reference dq has size ", dq.size(), ", expected ",
                        n_, " or 0");
  ORBITANK_THROW_UNLESS(tau_ff.size() == 0 || tau_ff.size() == n_,
                        "control cascade: joint reference tau_ff has size ", tau_ff.size(),
                        ", expected ", n_, " or 0");
  q_d_ = q;
  if (dq.size())
    dq_d_ = dq;
  else
    dq_d_.setZero();
  if (tau_ff.size())
    tau_ff_ = tau_ff;
  else
    tau_ff_.setZero();
  joint_ref_set_ = true;
  cartesian_target_ = false;
}

void ControlCascade::SetNullspacePosture(ConstRefVectorX q_n) {
  ORBITANK_THROW_UNLESS(q_n.size() == n_, "control cascade: null-space posture has size ",
                        q_n.size(), ", expected ", n_);
  posture_ = q_n;
  posture_set_ = true;
  impedance_->nullspace().SetPosture(posture_);
}

void ControlCascade::Saturate(double dt, RefVectorX u) {
  for (int j = 0; j < n_; ++j) {
    double lo = -u_max_[j], hi = u_max_[j];
    if (!first_tick_ && std::isfinite(u_prev_[j])) {
      lo = std::max(lo, u_prev_[j] - du_max_[j] * dt);
      hi = std::min(hi, u_prev_[j] + du_max_[j] * dt);
      if (lo > hi) lo = hi = std::max(-u_max_[j], std::min(u_max_[j], u_prev_[j]));
    }
    const double x = std::isfinite(u[j]) ? u[j] : 0.0;
    const double c = std::max(lo, std::min(hi, x));
    saturated_[j] = c != x;
    u[j] = c;
  }
}

void ControlCascade::Emit(Command* cmd) {
  if (cmd->u.size() != n_) cmd->u.setZero(n_);  // only on misuse
  cmd->u = u_;
  u_prev_ = u_;
  first_tick_ = false;
}

std::uint32_t ControlCascade::SafeHold(const Measurement& m, double dt, Command* cmd) {
  // Hold with damping: u = -d theta_dot (non-finite or missing entries read as 0).
  for (int j = 0; j < n_; ++j) {
    const double w = (m.dtheta.size() == n_ && std::isfinite(m.dtheta[j])) ? m.dtheta[j] : 0.0;
    u_[j] = -params_.hold_damping * w;
  }
  Saturate(dt, u_);
  Emit(cmd);
  need_reactivate_ = true;
  diag_.t = m.t;
  diag_.u = u_;
  diag_.status =
      kControlBadInput | supervisor_.status_bits() | (saturated_.any() ? kControlSaturated : 0u);
  diag_.supervisor = supervisor_.state();
  diag_.model_updated = false;
  diag_.safe_hold = true;
  FillTankDiagnostics(false);  // the tank keeps its energy through the hold: no flow
  return diag_.status;
}

bool ControlCascade::Reactivate(const Measurement& m) {
  if (!need_reactivate_) return true;
  const ControlMode keep = mode_;
  ActivateFrom(m);
  mode_ = prev_mode_ = keep;
  if (need_reactivate_) return false;
  first_tick_ = false;  // keep the rate limit across the recovery
  return true;
}

bool ControlCascade::UpdateModelTerms(const Measurement& m, double dt) {
  if (!impedance_->UpdateModel()) return false;
  gravity_.Update(q_full_);
  if (mode_ == ControlMode::kPosition && cartesian_target_) {
    const double dt_ik = dt * params_.model_update_period;
    if (supervisor_.failed_count() > 0) ik_->SetInactivePositions(q_hat_);  // failed: measured
    ik_->Step(m.X_WB, cart_ref_.X_WD, cart_ref_.V_D, dt_ik, m.V_B);
    ik_age_ = 0;
    // Inertial feed-forward of the reference's joint acceleration: the difference over one IK
    // step of the IK's open-loop rate (that of dq_ref would differentiate the navigation noise:
    // 20 Nm of white torque at 0.1 mm), times M_sigma, not (36)'s M + B_theta (unstable on a
    // light base: docs/interpretation.md#position-inertia).
    if (have_dq_ik_prev_) ddq_d_ = (ik_->dq_feedforward() - dq_ik_prev_) / dt_ik;
    dq_ik_prev_ = ik_->dq_feedforward();
    have_dq_ik_prev_ = true;
    tau_ff_pos_.noalias() = impedance_->PlantJointInertia() * ddq_d_;
  }
  return true;
}

std::uint32_t ControlCascade::OuterLoop(double w_pos, double dt) {
  std::uint32_t status = kControlOk;
  if (w_pos > 0.0) {
    integrator_hold_ = saturated_ || supervisor_.failed();  // no wind-up on a failed joint
    const VectorX& ff = cartesian_target_ ? tau_ff_pos_ : tau_ff_;
    position_.Compute(q_d_, dq_d_, ff, q_hat_, theta_, dtheta_, dt, integrator_hold_,
                      friction_.still(), tau_d_pos_);
  } else {
    tau_d_pos_.setZero();
  }
  if (w_pos < 1.0) {
    impedance_->SetDeflectionRate(deflection_rate_);  // the tank books at the motor rate
    status |= impedance_->Compute(cart_ref_, q_hat_, dq_hat_, dt, tau_d_imp_);
    // g(q_hat) outside N (gravity_compensation.hpp); the position loop's integrator holds it.
    if (gravity_.active()) tau_d_imp_ += gravity_.torque();
    BlendAfterReconfigure(dt);
  } else {
    tau_d_imp_.setZero();
    reconfigure_blend_ = 1.0;  // nothing to blend from: the position loop is preloaded instead
  }
  tau_d_ = w_pos * tau_d_pos_ + (1.0 - w_pos) * tau_d_imp_;
  tau_d_ = tau_d_.cwiseMax(-tau_d_max_).cwiseMin(tau_d_max_);
  MaskFailed(tau_d_);
  return status;
}

bool ControlCascade::InnerLoop(const Measurement& m, double w_pos, double dt) {
  // Joint level: (11) + friction observer, and -K_D theta_dot in position mode
  // (interpretation.md#table-1).
  UpdateObserverHold(w_pos);
  const VectorX& tau_f_hat = friction_.Estimate(m.theta, m.dtheta);
  torque_.Compute(tau_d_, m.tau, tau_f_hat, u_);
  position_.MotorDamping(m.dtheta, kd_term_);
  u_ += w_pos * kd_term_;
  MaskFailed(u_);  // a failed motor is not driven (the rate limit ramps it to 0)
  if (!u_.allFinite()) return false;
  Saturate(dt, u_);
  u_c_ = u_ - tau_f_hat;  // what the nominal motor model sees (applied command minus estimate)
  friction_.Propagate(u_c_, m.tau, dt);
  return true;
}

std::uint32_t ControlCascade::Update(const Measurement& raw, double dt, Command* cmd) {
  if (!(std::isfinite(dt) && dt > 0.0)) dt = 2.5e-4;
  if (!active_) Activate(raw);
  if (!supervisor_.Check(raw, dt) || supervisor_.state() == SupervisorState::kSafeHold) {
    return SafeHold(raw, dt, cmd);
  }
  const Measurement& m = supervisor_.clean();  // bridged where implausible
  if (!MeasurementFinite(m) || !Reactivate(m)) return SafeHold(m, dt, cmd);
  ComputeLinkEstimate(m);
  impedance_->UpdateKinematics(q_full_, v_full_);
  const bool reconfigure = supervisor_.drives().generation() != fail_generation_;
  if (reconfigure) Reconfigure();
  const bool model_tick = reconfigure || (tick_ % params_.model_update_period) == 0;
  ++tick_;
  if (model_tick && !UpdateModelTerms(m, dt)) return SafeHold(m, dt, cmd);
  torque_.UpdateTorqueRate(m.tau, m.dtau, dt);
  if (mode_ == ControlMode::kPosition && cartesian_target_) InterpolateIkReference(dt);
  if (reconfigure) PreloadAfterReconfigure();

  const double w_pos = PositionWeight(dt);  // mode blend
  std::uint32_t status = OuterLoop(w_pos, dt);
  if (!tau_d_.allFinite()) return SafeHold(m, dt, cmd);
  if (!InnerLoop(m, w_pos, dt)) return SafeHold(m, dt, cmd);
  if (saturated_.any()) status |= kControlSaturated;
  supervisor_.ObserveDrives(u_, friction_.estimate(), dt);
  status |= supervisor_.status_bits();
  Emit(cmd);
  diag_.status = status;
  FillDiagnostics(m, w_pos, model_tick, w_pos < 1.0);
  return status;
}

void ControlCascade::FillDiagnostics(const Measurement& m, double w_pos, bool model_tick,
                                     bool impedance_ran) {
  CascadeDiagnostics& d = diag_;
  const CartesianImpedanceState& s = impedance_->state();
  const CartesianImpedanceController& imp = *impedance_;
  d.t = m.t;
  d.mode = mode_;
  d.supervisor = supervisor_.state();
  d.failed_joints = 0;
  for (int j = 0; j < n_ && j < 32; ++j) {
    if (supervisor_.failed()[j]) d.failed_joints |= 1u << j;
  }
  d.mode_blend = SmoothStep(blend_);
  d.model_updated = model_tick;
  d.safe_hold = false;
  d.X_WT = s.X_WT;
  d.X_WD = cart_ref_.X_WD;
  // The impedance law computed this error already when it ran this tick (same pose, same
  // reference).
  const PoseError err = impedance_ran ? s.error : ComputePoseError(s.X_WT, cart_ref_.X_WD);
  d.e_x = err.e;
  d.e_dot = s.V_T - cart_ref_.V_D;
  d.position_error = err.e.head<3>().norm();
  d.orientation_error = err.angle;
  d.q_hat = q_hat_;
  d.dq_hat = dq_hat_;
  d.q_ref = q_d_;
  d.tau_d = tau_d_;
  d.u = u_;
  d.tau_f_hat = friction_.estimate();
  d.F_c = w_pos < 1.0 ? s.F_c : Vector6::Zero();
  d.F_ff = w_pos < 1.0 ? s.F_ff : Vector6::Zero();
  d.tau_null = (1.0 - w_pos) * imp.nullspace_torque();  // preallocated: no allocation
  if (model_tick) {
    const ImpedanceGains& g = imp.gains().gains();
    d.K_c = g.K_c;
    d.D_c = g.D_c;
    d.K_c_const = imp.gains().K_c_const();
    d.K_w = g.K_w;
    d.lambda_inv_min = s.lambda_inv_min;
    d.singularity_measure = s.singularity_measure;
    d.kconst_below_kc = s.kconst_below_kc;
  }
  FillTankDiagnostics(true);
}

}  // namespace orbitank
