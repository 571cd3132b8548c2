// Reconfiguration of the cascade around failed drives (docs/controllers.md#supervisor).
#include "orbitank/control/control_cascade.hpp"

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
}

void ControlCascade::PreloadAfterReconfigure() {
  // After this tick's IK step with the remaining joints (its reference moves at the switch: the
  // failed joint is pinned where it stopped, the others take over): the integrator takes over
  // the torque applied now at the new reference, on the motor-side state as in EnterPosition.
  if (mode_ == ControlMode::kPosition && cartesian_target_)
    position_.Preload(tau_d_, q_d_, dq_d_, theta_, dtheta_, tau_ff_pos_);
}

}  // namespace orbitank
