// Reconfiguration of the cascade around failed drives (docs/controllers.md#supervisor).
#include "orbitank/control/control_cascade.hpp"

#include <algorithm>

#include "orbitank/control/smooth_step.hpp"

namespace orbitank {

void ControlCascade::DeclareJointFailure(int joint, JointFailure kind) {
  supervisor_.DeclareJointFailure(joint, kind);
}

void ControlCascade::MaskFailed(RefVectorX v) const {
  const auto& failed = supervisor_.failed();
  for (int j = 0; j < n_; ++j) {
    if (failed[j]) v[j] = 0.0;
  }
}

void ControlCascade::Reconfigure() {
  // The task continues with the remaining drives: the failed ones leave the task Jacobian, the
  // task inertia and so the null-space projector (23) of the impedance law, and the IK. The
  // tank books the change of the task inertia like any model update (34); the position
  // integrator takes over the torque applied now (PreloadAfterReconfigure, bumpless as for a
  // mode switch).
  fail_generation_ = supervisor_.drives().generation();
  impedance_->SetJointMask(supervisor_.failed());
  ik_active_ = !supervisor_.failed();
  ik_->SetActiveJoints(ik_active_);
  ik_->SetInactivePositions(q_hat_);
  // The IK's rates change their distribution over the joints at once: differencing across the
  // switch would read that as an acceleration (a 50 Nm feed-forward pulse on joint 1 for a lock
  // of joint 3); the feed-forward keeps the last acceleration until the next IK step.
  have_dq_ik_prev_ = false;
  // Impedance mode: the law with one joint fewer gives the healthy joints another torque at once
  // (2.0 Nm in one tick on joint 1 for a lock of joint 3, 22x the normal change); it takes
  // over from the last tick's torque along a C^1 blend instead (BlendAfterReconfigure).
  tau_d_imp_held_ = tau_d_imp_;
  reconfigure_blend_ = params_.reconfigure_blend_time > 0.0 ? 0.0 : 1.0;
}

void ControlCascade::BlendAfterReconfigure(double dt) {
  if (reconfigure_blend_ >= 1.0) return;
  reconfigure_blend_ = std::min(1.0, reconfigure_blend_ + dt / params_.reconfigure_blend_time);
  const double w = SmoothStep(reconfigure_blend_);
  tau_d_imp_ = w * tau_d_imp_ + (1.0 - w) * tau_d_imp_held_;
}

void ControlCascade::PreloadAfterReconfigure() {
  // After this tick's IK step with the remaining joints (its reference moves at the switch: the
  // failed joint is pinned where it stopped, the others take over): the integrator takes over
  // the torque applied now at the new reference, on the motor-side state as in EnterPosition.
  if (mode_ == ControlMode::kPosition && cartesian_target_)
    position_.Preload(tau_d_, q_d_, dq_d_, theta_, dtheta_, tau_ff_pos_);
}

}  // namespace orbitank
