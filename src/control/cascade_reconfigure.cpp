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
  // integrator takes over the torque applied now (bumpless, as for a mode switch).
  fail_generation_ = supervisor_.drives().generation();
  impedance_->SetJointMask(supervisor_.failed());
  ik_active_ = !supervisor_.failed();
  ik_->SetActiveJoints(ik_active_);
  ik_->SetInactivePositions(q_hat_);
  if (mode_ == ControlMode::kPosition && cartesian_target_) {
    q_d_ = ik_->q_ref();
    position_.Preload(tau_d_, q_d_, dq_d_, q_hat_, dq_hat_, tau_ff_);
  }
}

}  // namespace orbitank
