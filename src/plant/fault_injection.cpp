// Validation of an injected fault (plant/fault_injection.hpp), once at configuration.
#include "orbitank/plant/fault_injection.hpp"

#include <cmath>

namespace orbitank {

void Fault::Validate(const ParamPath& at, const ParamContext& ctx) const {
  at.Check(std::isfinite(start) && start >= 0.0, "start", "must be finite and >= 0, got ", start);
  if (duration) {
    at.Check(std::isfinite(*duration) && *duration > 0.0, "duration",
             "must be finite and > 0 (omit it for a permanent fault), got ", *duration);
  }
  const bool actuator = IsActuatorFault(kind);
  const bool joint_fault = actuator || IsJointChannel(channel);
  if (joint_fault) {
    at.Check(joint >= 0 && (ctx.njoints < 0 || joint <= ctx.njoints), "joint", "must be in [0, ",
             ctx.njoints, "] (1-based, 0 = every joint), got ", joint);
    at.Check(component == 0, "component", "applies to navigation and wrench faults only");
  } else {
    at.Check(joint == 0, "joint", "applies to joint channels and actuator faults only");
    const int most = channel == FaultChannel::kNavigation ? 3 : 6;
    at.Check(component >= 0 && component <= most, "component", "must be in [0, ", most,
             "] for the ", EnumName(channel), " channel, got ", component);
  }
  switch (kind) {
    case FaultKind::kBias:
    case FaultKind::kSpikes:
      at.Check(std::isfinite(magnitude) && magnitude != 0.0, "magnitude",
               "must be finite and non-zero for ", EnumName(kind), ", got ", magnitude);
      break;
    case FaultKind::kNoise:
    case FaultKind::kSaturation:
    case FaultKind::kTorqueLimit:
    case FaultKind::kTorqueScale:
      at.Check(std::isfinite(magnitude) && magnitude >= 0.0, "magnitude",
               "must be finite and >= 0 for ", EnumName(kind), ", got ", magnitude);
      break;
    default:
      break;
  }
  if (kind == FaultKind::kTorqueScale) {
    at.Check(magnitude <= 1.0, "magnitude", "a motor delivers at most its command (<= 1), got ",
             magnitude);
  }
  if (kind == FaultKind::kSpikes || kind == FaultKind::kIntermittent) {
    at.Check(probability > 0.0 && probability <= 1.0, "probability", "must be in (0, 1], got ",
             probability);
  }
  if (kind == FaultKind::kDelay) {
    at.Check(delay_ticks >= 1 && delay_ticks <= 100000, "delay_ticks",
             "must be in [1, 100000], got ", delay_ticks);
  }
  const bool flaggable = kind == FaultKind::kDropout || kind == FaultKind::kIntermittent;
  at.Check(flaggable || !flag, "flag", "applies to dropout and intermittent faults only");
}

}  // namespace orbitank
