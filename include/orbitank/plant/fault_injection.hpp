// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Injected faults (docs/scenarios.md#faults): a sensor channel or a drive misbehaves in a time
// window. The plant applies them in its own stage (src/plant/fault_stage.cpp): sensor faults
// after the sensor model (noise, quantization, delay), actuator faults after the command's
// saturation and rate limit. Seeded and allocation-free after setup (Plant::SetFaults).
//
// The sensor taxonomy follows PX4's failure injection (off, stuck, garbage, wrong, slow/delayed,
// intermittent): nan (garbage), dropout (off: the last value held, optionally flagged stale),
// stuck (frozen at the value at onset, never flagged), bias (wrong), spikes and noise (garbage),
// delay (delayed), intermittent (samples lost at random, held), saturation (clipped range).
#include <cstdint>
#include <optional>
#include <vector>

#include "orbitank/common/enum_names.hpp"
#include "orbitank/common/param_visitor.hpp"

namespace orbitank {

enum class FaultKind {
  // Sensor faults (on `channel`).
  kNaN,           ///< the reading is NaN
  kDropout,       ///< no new sample: the last value is held (stale bit set when `flag`)
  kStuck,         ///< frozen at the value read at onset, never flagged
  kBias,          ///< + magnitude
  kSpikes,        ///< + or - magnitude on a sample with probability `probability`
  kNoise,         ///< + white noise of standard deviation magnitude
  kDelay,         ///< the reading of delay_ticks samples ago
  kIntermittent,  ///< each sample lost with probability `probability` (held; stale when `flag`)
  kSaturation,    ///< clipped to [-magnitude, magnitude]
  // Actuator faults (on `joint`).
  kLock,         ///< the motor brake engages: motor at rest, whatever the command
  kLimp,         ///< the motor delivers no torque
  kTorqueLimit,  ///< |u| <= magnitude [Nm]
  kTorqueScale,  ///< the motor delivers magnitude x its command
};
constexpr EnumTable<FaultKind, 13> EnumNamesOf(FaultKind) {
  return {{{"nan", FaultKind::kNaN},
           {"dropout", FaultKind::kDropout},
           {"stuck", FaultKind::kStuck},
           {"bias", FaultKind::kBias},
           {"spikes", FaultKind::kSpikes},
           {"noise", FaultKind::kNoise},
           {"delay", FaultKind::kDelay},
           {"intermittent", FaultKind::kIntermittent},
           {"saturation", FaultKind::kSaturation},
           {"lock", FaultKind::kLock},
           {"limp", FaultKind::kLimp},
           {"torque_limit", FaultKind::kTorqueLimit},
           {"torque_scale", FaultKind::kTorqueScale}}};
}

/// True for the kinds that act on a drive rather than on a sensor channel.
constexpr bool IsActuatorFault(FaultKind k) { return k >= FaultKind::kLock; }

/// Which reading a sensor fault corrupts.
enum class FaultChannel {
  kTheta,       ///< motor encoder of `joint`
  kDtheta,      ///< motor rate
  kTau,         ///< joint torque sensor
  kDtau,        ///< torque rate
  kNavigation,  ///< base pose and twist (value faults: the position, `component` 1..3)
  kWrench,      ///< wrist F/T sensor (value faults: `component` 1..6 of [force; torque])
};
constexpr EnumTable<FaultChannel, 6> EnumNamesOf(FaultChannel) {
  return {{{"theta", FaultChannel::kTheta},
           {"dtheta", FaultChannel::kDtheta},
           {"tau", FaultChannel::kTau},
           {"dtau", FaultChannel::kDtau},
           {"navigation", FaultChannel::kNavigation},
           {"wrench", FaultChannel::kWrench}}};
}

constexpr bool IsJointChannel(FaultChannel c) { return c <= FaultChannel::kDtau; }

/// One injected fault, active for start <= t < start + duration (no duration: to the end).
struct Fault {
  FaultKind kind = FaultKind::kNaN;
  FaultChannel channel = FaultChannel::kTau;
  int joint = 0;       ///< 1-based joint (joint channels, actuator faults); 0 = every joint
  int component = 0;   ///< 1-based component of navigation / wrench value faults; 0 = all
  double start = 0.0;  ///< [s]
  std::optional<double> duration;  ///< [s]; unset: until the end of the run
  double magnitude = 0.0;          ///< bias, spike, noise std, saturation or torque limit, scale
  double probability = 0.1;        ///< per sample (spikes, intermittent)
  int delay_ticks = 0;             ///< extra delay (delay)
  bool flag = false;               ///< dropout / intermittent: the stale bit is set
  std::uint64_t seed = 1;          ///< of this fault's random draws

  bool ActiveAt(double t) const { return t >= start && (!duration || t < start + *duration); }

  /// Every key of the schema; a key that does not apply to the kind (and channel) is refused
  /// by the reader, left out by the writer (NotApplicable).
  void Visit(ParamVisitor& v);
  /// Why `key` does not apply to this kind and channel (e.g. channel of an actuator fault);
  /// nullptr where it applies.
  const char* NotApplicable(const char* key) const;
  /// No key that does not apply to the kind away from its default (for faults built in code),
  /// joint in [0, n], component in range, finite times with duration > 0, magnitude /
  /// probability / delay in range for the kind.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
};

/// Which faults of a schedule were active in the last tick: bit i for fault i (i < 64).
using FaultMask = std::uint64_t;

}  // namespace orbitank
