// Validation of an injected fault (plant/fault_injection.hpp), once at configuration.
#include "orbitank/plant/fault_injection.hpp"

#include <cmath>
#include <cstring>

#include "orbitank/plant/physical_bounds.hpp"

namespace orbitank {

namespace {

bool Is(FaultKind k, std::initializer_list<FaultKind> kinds) {
  for (FaultKind x : kinds)
    if (k == x) return true;
  return false;
}

}  // namespace

void Fault::Visit(ParamVisitor& v) {
  v("kind", kind, "",
    "nan, dropout, stuck, bias, spikes, noise, delay, intermittent, "
    "saturation (sensor); lock, limp, torque_limit, torque_scale (actuator)");
  // Each key below is visited where it applies to the kind (and channel) read before it.
  auto applies = [&](const char* key) {
    const char* why = NotApplicable(key);
    return v.Applies(key, why == nullptr, why);
  };
  if (applies("channel"))
    v("channel", channel, "", "sensor faults: theta, dtheta, tau, dtau, navigation, wrench");
  if (applies("joint"))
    v("joint", joint, "", "1-based joint (joint channels, actuator faults); 0 = every joint");
  if (applies("component"))
    v("component", component, "",
      "wrench 1..6 (every kind), navigation position 1..3 (bias, spikes, noise, saturation); "
      "0 = all");
  v("start", start, "s", "onset");
  v("duration", duration, "s", "length of the window; unset = until the end");
  if (applies("magnitude"))
    v("magnitude", magnitude, "",
      "bias / spike / noise std / saturation limit (channel units), torque limit [Nm], scale");
  if (applies("probability"))
    v("probability", probability, "", "per-sample probability (spikes, intermittent)");
  if (applies("delay_ticks"))
    v("delay_ticks", delay_ticks, "", "extra delay in control ticks (delay)");
  if (applies("flag"))
    v("flag", flag, "", "dropout / intermittent: the measurement flags the held value as stale");
  if (applies("seed"))
    v("seed", seed, "", "seed of the fault's random draws (spikes, noise, intermittent)");
}

const char* Fault::NotApplicable(const char* key) const {
  using K = FaultKind;
  const bool actuator = IsActuatorFault(kind);
  auto is = [&](const char* k) { return std::strcmp(key, k) == 0; };
  if (is("channel") && actuator)
    return "does not apply to an actuator fault (lock, limp, torque_limit, torque_scale act on "
           "the drive of `joint`)";
  if (is("joint") && !actuator && !IsJointChannel(channel))
    return "applies to the joint channels (theta, dtheta, tau, dtau) and actuator faults only";
  if (is("component")) {
    const bool value = Is(kind, {K::kBias, K::kSpikes, K::kNoise, K::kSaturation});
    if (actuator || IsJointChannel(channel))
      return "applies to wrench and navigation faults only (joint channels and drives use "
             "`joint`)";
    if (channel == FaultChannel::kNavigation && !value)
      return "applies to navigation's bias, spikes, noise and saturation only (the other kinds "
             "act on the whole pose and twist)";
  }
  if (is("magnitude") && !Is(kind, {K::kBias, K::kSpikes, K::kNoise, K::kSaturation,
                                    K::kTorqueLimit, K::kTorqueScale}))
    return "applies to bias, spikes, noise, saturation, torque_limit and torque_scale only";
  if (is("probability") && !Is(kind, {K::kSpikes, K::kIntermittent}))
    return "applies to spikes and intermittent faults only";
  if (is("delay_ticks") && kind != K::kDelay) return "applies to delay faults only";
  if (is("flag") && !Is(kind, {K::kDropout, K::kIntermittent}))
    return "applies to dropout and intermittent faults only";
  if (is("seed") && !Is(kind, {K::kSpikes, K::kNoise, K::kIntermittent}))
    return "applies to the random kinds (spikes, noise, intermittent) only";
  return nullptr;
}

void Fault::Validate(const ParamPath& at, const ParamContext& ctx) const {
  // A fault built in code: a key that does not apply must keep its default (the reader
  // refuses it anyway).
  const Fault d;
  const std::pair<const char*, bool> moved[] = {{"channel", channel != d.channel},
                                                {"joint", joint != d.joint},
                                                {"component", component != d.component},
                                                {"magnitude", magnitude != d.magnitude},
                                                {"probability", probability != d.probability},
                                                {"delay_ticks", delay_ticks != d.delay_ticks},
                                                {"flag", flag != d.flag},
                                                {"seed", seed != d.seed}};
  for (const auto& [key, set] : moved) {
    const char* why = NotApplicable(key);
    at.Check(!set || why == nullptr, key, why ? why : "");
  }
  at.Check(std::isfinite(start) && start >= 0.0, "start", "must be finite and >= 0, got ", start);
  if (duration) {
    at.Check(std::isfinite(*duration) && *duration > 0.0, "duration",
             "must be finite and > 0 (omit it for a permanent fault), got ", *duration);
  }
  if (IsActuatorFault(kind) || IsJointChannel(channel)) {
    at.Check(joint >= 0 && (ctx.njoints < 0 || joint <= ctx.njoints), "joint", "must be in [0, ",
             ctx.njoints, "] (1-based, 0 = every joint), got ", joint);
  } else {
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
    if (ctx.control_rate_hz > 0.0) {
      const long most = std::lround(bounds::kMaxFaultDelay * ctx.control_rate_hz);
      at.Check(delay_ticks <= most, "delay_ticks", "must be at most ", most, " ticks (",
               bounds::kMaxFaultDelay, " s at ", ctx.control_rate_hz,
               " Hz; an older reading is a frozen channel: kind stuck), got ", delay_ticks);
    }
  }
}

}  // namespace orbitank
