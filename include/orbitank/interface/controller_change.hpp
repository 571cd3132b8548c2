// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// An online change of a controller's parameters: what a scenario's timed event (docs/scenarios.md,
// `events:`) asks the controller to change at one tick. Fields left at their "keep" value stay as
// they are. Built at setup (the scenario check asks Controller::ChangeProblem whether the
// controller can apply it), applied by Controller::ApplyChange in the loop: fixed-size, so the
// change itself allocates nothing.
#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

/// Mode request of a change (the cascade's impedance / position, control_cascade.hpp).
enum class ModeRequest { kKeep, kImpedance, kPosition };
/// Energy tank request of a change.
enum class TankRequest { kKeep, kOn, kOff };

struct ControllerChange {
  bool set_stiffness = false;  ///< new desired Cartesian stiffness K_d [N/m, Nm/rad]
  Vector6 stiffness = Vector6::Zero();
  bool set_damping = false;  ///< new Cartesian damping ratios D_xi
  Vector6 damping_ratio = Vector6::Zero();
  /// Stiffness and damping move to the new values along a C^1 ramp of this length [s] (> 0).
  double ramp_time = 0.2;
  ModeRequest mode = ModeRequest::kKeep;
  TankRequest tank = TankRequest::kKeep;
  bool set_nullspace = false;  ///< new null-space gains K_n, D_n of (14), ramped as the stiffness
  double nullspace_stiffness = 0.0, nullspace_damping = 0.0;

  bool empty() const {
    return !set_stiffness && !set_damping && mode == ModeRequest::kKeep &&
           tank == TankRequest::kKeep && !set_nullspace;
  }
};

}  // namespace orbitank
