// ControlCascade's online changes (timed events of a scenario, docs/scenarios.md#events): what
// it accepts at configuration time and how it applies them in the loop without a jump.
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"

namespace orbitank {

std::string ControlCascade::ChangeProblem(const ControllerChange& c) const {
  if (c.set_stiffness || c.set_damping) {
    ImpedanceGainParams g = params_.impedance.gains;  // the same rules as the configured gains
    if (c.set_stiffness) g.stiffness = c.stiffness;
    if (c.set_damping) g.damping_ratio = c.damping_ratio;
    try {
      g.Validate(ParamPath("gains"));
    } catch (const ConfigError& e) {
      return e.what();
    }
  }
  const bool ramped = c.set_stiffness || c.set_damping || c.set_nullspace;
  if (ramped && !(std::isfinite(c.ramp_time) && c.ramp_time > 0.0))
    return "a gain change needs a ramp_time > 0 (a step is not safe online)";
  return "";
}

void ControlCascade::ApplyChange(const ControllerChange& c) {
  CartesianImpedanceController& imp = *impedance_;
  if (c.set_stiffness || c.set_damping) {
    const ImpedanceGainParams& g = imp.gains().params();
    imp.RetargetGains(c.set_stiffness ? c.stiffness : g.stiffness,
                      c.set_damping ? c.damping_ratio : g.damping_ratio, c.ramp_time);
  }
  if (c.set_nullspace) {
    NullspaceTask& ns = imp.nullspace();
    ns.Retarget(c.nullspace_stiffness >= 0.0 ? c.nullspace_stiffness : ns.stiffness(),
                c.nullspace_damping >= 0.0 ? c.nullspace_damping : ns.damping(), c.ramp_time);
  }
  if (c.tank != TankRequest::kKeep) imp.SetTankEnabled(c.tank == TankRequest::kOn);
  if (c.mode != ModeRequest::kKeep)
    SetMode(c.mode == ModeRequest::kPosition ? ControlMode::kPosition : ControlMode::kImpedance);
}

}  // namespace orbitank
