#include "joint_pd_controller.hpp"

#include "orbitank/scenario/controller_registry.hpp"

namespace orbitank {

// The one registration line: scenarios can now say `controller: {type: joint_pd}`.
static const ControllerRegistration<JointPdController, JointPdParams> kJointPd(
    "joint_pd", "example: joint PD holding the start configuration");

JointPdController::JointPdController(const Robot& robot, const JointPdParams& params)
    : params_(params), theta_0_(VectorX::Zero(robot.model.njoints)) {
  params.Validate(ParamPath("joint_pd"), {robot.model.njoints});
}

void JointPdController::Activate(const Measurement& m) { theta_0_ = m.theta; }

std::uint32_t JointPdController::Update(const Measurement& m, double, Command* cmd) {
  const double lim = params_.max_torque;
  cmd->u = (params_.stiffness * (theta_0_ - m.theta) - params_.damping * m.dtheta)
               .cwiseMax(-lim)
               .cwiseMin(lim);
  if (cmd->u.allFinite()) return kControlOk;
  cmd->u.setZero();  // never a non-finite command
  return kControlBadInput;
}

}  // namespace orbitank
