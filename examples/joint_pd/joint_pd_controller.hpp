#pragma once
// Worked example of docs/adding_a_controller.md: a joint PD on the motor positions that holds the
// configuration at activation, u = K_p (theta_0 - theta) - K_d theta_dot, saturated at u_max.
// The test suite compiles this file pair and runs it from a scenario (controller.type: joint_pd).
#include "orbitank/common/param_visitor.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

struct JointPdParams {
  double stiffness = 200.0;  ///< K_p [Nm/rad], every joint
  double damping = 40.0;     ///< K_d [Nm s/rad], every joint
  double max_torque = 50.0;  ///< |u| limit [Nm]

  void Visit(ParamVisitor& v) {
    v("stiffness", stiffness, "Nm/rad", "K_p of every joint");
    v("damping", damping, "Nm s/rad", "K_d of every joint");
    v("max_torque", max_torque, "Nm", "|u| limit");
  }
  void Validate(const ParamPath& at, const ParamContext& = {}) const {
    at.CheckAtLeast("stiffness", stiffness, 0.0);
    at.CheckAtLeast("damping", damping, 0.0);
    at.CheckPositive("max_torque", max_torque);
  }
};

class JointPdController : public Controller {
 public:
  JointPdController(const Robot& robot, const JointPdParams& params);

  void Activate(const Measurement& m) override;
  std::uint32_t Update(const Measurement& m, double dt, Command* cmd) override;
  const char* name() const override { return "joint_pd"; }

 private:
  JointPdParams params_;
  VectorX theta_0_;
};

}  // namespace orbitank
