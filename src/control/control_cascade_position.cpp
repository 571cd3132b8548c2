// ControlCascade, position mode: the pole placement of the joint position controller on each
// joint's two-mass model at the current model (state_feedback_design.hpp), and its check at the
// robot's home pose (docs/controllers.md, "Joint position controller").
#include <algorithm>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"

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

}  // namespace orbitank
