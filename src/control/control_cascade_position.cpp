// ControlCascade, position mode: the pole placement of the joint position controller on each
// joint's two-mass model at the current model (state_feedback_design.hpp), and its check at the
// robot's home pose (docs/controllers.md, "Joint position controller"); entering the mode, its
// blend weight and the IK reference between IK steps.
#include <algorithm>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/control/smooth_step.hpp"

namespace orbitank {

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

}  // namespace orbitank
