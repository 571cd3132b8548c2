// ControlCascade, position mode: the pole placement of the joint position controller on each
// joint's two-mass model at the current model (state_feedback_design.hpp), and its check at the
// robot's home pose (docs/controllers.md, "Joint position controller"); entering the mode, its
// blend weight, the IK reference between IK steps and the friction observer's standstill hold.
#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/control/smooth_step.hpp"

namespace orbitank {

namespace {
// max |q_d - q_hat| [rad] below which the observer's standstill hold may act (0.08 mm at 0.8 m).
constexpr double kHoldError = 1e-4;
// A joint whose share of the reference's joint rate is below this is not moved by the path.
constexpr double kRestShare = 0.01;
}  // namespace

void ControlCascade::RequireStablePositionDesign() {
  // The position loop's poles are placed on the model at the robot's home pose: a bandwidth
  // that cannot be stabilized there is a configuration error (also for `orbitank check`).
  const Model& model = robot_.model;
  if (robot_.q_home.size() == n_) q_full_.segment(model.joint_q_offset(), n_) = robot_.q_home;
  impedance_->UpdateKinematics(q_full_, v_full_);
  ORBITANK_THROW_UNLESS(impedance_->UpdateModel(), "control cascade: the model of robot '",
                        robot_.name, "' is singular at its home pose");
  ORBITANK_THROW_UNLESS(DesignPosition(),
                        "control cascade: controller.position_bandwidth_hz: ", position_.reason());
  q_full_ = model.Neutral();
}

bool ControlCascade::DesignPosition() {
  // Each joint's two-mass model: link inertia = diagonal of the law's task inertia without the
  // shaped motor inertia B_theta it contains (M_sigma on the floating base).
  const MatrixX& M = impedance_->task_inertia();
  bool ok = true;
  for (int j = 0; j < n_; ++j) {
    TwoMassJoint joint;
    joint.M = std::max(M(j, j) - b_theta_[j], 1e-6);
    joint.B = robot_.drives[j].motor_inertia;
    joint.K = robot_.drives[j].stiffness;
    joint.k_T = params_.torque.k_T[j];
    joint.k_S = params_.torque.k_S[j];
    joint.k_D = params_.position.k_D[j];
    joint.integrate_motor = K_inv_[j] == 0.0;
    ok = position_.DesignJoint(j, joint) && ok;
  }
  return ok;
}

void ControlCascade::EnterPosition() {
  if (cartesian_target_) {
    ik_->Reset(q_hat_);
    q_d_ = q_hat_;
    dq_d_ = dq_hat_;  // during a motion: take it over at its current rate (bumpless)
  } else if (!joint_ref_set_) {
    q_d_ = q_hat_;
    dq_d_.setZero();
  }
  have_dq_ik_prev_ = false;
  ddq_d_.setZero();
  tau_ff_pos_ = tau_ff_;
  // Bumpless: the integrator takes over the torque applied right now.
  position_.Preload(tau_d_, q_d_, dq_d_, theta_, dtheta_, tau_ff_pos_);
}

void ControlCascade::InterpolateIkReference(double dt) {
  // The IK's q_ref belongs to the end of its step (one model period ahead): between IK steps the
  // joint reference runs along dq_ref, so it is neither ahead nor stepwise.
  const double ahead = dt * (params_.model_update_period - ik_age_);
  q_d_ = ik_->q_ref() - ahead * ik_->dq_ref();
  dq_d_ = ik_->dq_ref();
  ++ik_age_;
}

double ControlCascade::PositionWeight(double dt) {
  if (blend_ < 1.0) {
    blend_ =
        params_.mode_blend_time > 0.0 ? std::min(1.0, blend_ + dt / params_.mode_blend_time) : 1.0;
  }
  const double s = SmoothStep(blend_);
  const bool blending = blend_ < 1.0 || s < 1.0;
  return (mode_ == ControlMode::kPosition) ? s : (blending ? 1.0 - s : 0.0);
}

void ControlCascade::UpdateObserverHold(double w_pos) {
  // Standstill hold of the observer (and the integrator), per joint: position mode, the joint's
  // reference at rest and the joint within kHoldError of it. "At rest" is the joint's share of
  // the reference's open-loop joint rate, J^+ V_D with a Cartesian target: a joint the path does
  // not move (below kRestShare of the fastest joint; every joint once the reference stops) is
  // held by stiction, where the observer would only hunt around zero speed (the Coulomb torque
  // flips with the speed's sign, the estimate follows 15 Hz late: a limit cycle of 10-20 Hz,
  // docs/controllers.md "Standstill"). A joint the path moves, however slowly at its start or
  // end, keeps the observer: it must help the motor break away. J^+ V_D holds neither the
  // pose-error feedback on the noisy navigation reading nor the measured base twist (which
  // carries the arm's own hunting back into dq_ref).
  const bool on = mode_ == ControlMode::kPosition && w_pos >= 1.0;
  const VectorX& rate = cartesian_target_ ? ik_->dq_task() : dq_d_;
  const double at_rest = kRestShare * rate.cwiseAbs().maxCoeff();
  for (int j = 0; j < n_; ++j) {
    observer_hold_[j] =
        on && std::abs(rate[j]) <= at_rest && std::abs(q_d_[j] - q_hat_[j]) < kHoldError;
  }
  friction_.SetStandstillHold(observer_hold_);
}

}  // namespace orbitank
