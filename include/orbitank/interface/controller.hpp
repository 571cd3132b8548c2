// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Controller lifecycle (ros2_control style): construct + Configure may allocate and throw
// (ConfigError); Activate and Update are real-time safe: no allocation, no exception.
#include <cstdint>
#include <string>

#include "orbitank/interface/controller_change.hpp"
#include "orbitank/interface/measurement.hpp"
#include "orbitank/interface/reference.hpp"
#include "orbitank/interface/telemetry.hpp"

namespace orbitank {

/// Bit flags a controller reports from Update.
enum ControlStatus : std::uint32_t {
  kControlOk = 0,
  kControlSaturated = 1u << 0,  ///< torque or torque-rate limit active
  kControlSingular = 1u << 1,   ///< singularity-robust inversion active
  kControlBadInput = 1u << 2,   ///< non-finite measurement: safe fallback applied
  kControlTankEmpty = 1u << 3,  ///< energy tank at its lower bound, non-passive terms off
  kControlTankDeficit =
      1u << 4,  ///< the tank could not pay a booked outflow (T hit 0): passivity not guaranteed
  kControlSensorFault =
      1u << 5,  ///< implausible or stale reading: bridged by its prediction (or F/T reported)
  kControlJointFailed = 1u << 6,  ///< a drive failed: the controller runs without it
  kControlSafeHold = 1u << 7,     ///< latched safe hold (hold with damping until re-activated)
  kControlDriveWeak = 1u << 8,    ///< a drive delivers less torque than commanded (still used)
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Reset internal states (integrators, observers, tank, filters) to the measured state so
  /// that the first command is continuous. Real-time safe.
  virtual void Activate(const Measurement& m) = 0;
  /// One control tick of period dt: read m, write cmd->u. Real-time safe. Returns ControlStatus
  /// bits.
  virtual std::uint32_t Update(const Measurement& m, double dt, Command* cmd) = 0;
  virtual const char* name() const = 0;
  /// Desired TCP motion, for controllers that follow one (others ignore it). Real-time safe.
  virtual void SetCartesianReference(const CartesianReference& /*ref*/) {}
  /// What the controller reports for logs and metrics (nullptr: nothing), read after Update.
  virtual const Telemetry* telemetry() const { return nullptr; }
  /// Why the controller cannot apply `change` online ("" = it can). Configuration time: the
  /// scenario check asks this for every timed event before a run starts.
  virtual std::string ChangeProblem(const ControllerChange& /*change*/) const {
    return "this controller accepts no online changes";
  }
  /// Applies a change ChangeProblem accepted (timed events). Real-time safe.
  virtual void ApplyChange(const ControllerChange& /*change*/) {}
  /// Gains of the controller's joint torque loop (11) per joint, k_T = K_T K^-1 and
  /// k_S = K_S K^-1 [s]: they shape the drives the energy books see (B_theta = (I + K_T)^-1 B).
  /// false (outputs untouched): no torque loop, the drives are unshaped. Not real-time.
  virtual bool TorqueLoopGains(VectorX* /*k_T*/, VectorX* /*k_S*/) const { return false; }
  /// Whether the task law treats the base as fixed (law (36) under P.4): the energy books then
  /// count the task spring's reaction on a floating base as a port. Default: a law that does not
  /// model the base.
  virtual bool IgnoresBaseMotion() const { return true; }
};

}  // namespace orbitank
