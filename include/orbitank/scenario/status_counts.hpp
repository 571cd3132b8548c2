// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// How many control ticks a run spent in each exceptional state (docs/scenarios.md, "Verdict"):
// the controller's status bits (interface/controller.hpp), the plant's joints beyond their
// limits, and non-finite values. A run that spent seconds singular or saturated must not read
// as clean; the verdict (verdict.hpp) fails runs with a deficit, a passed joint limit or a NaN.
// Add() allocates nothing.
#include <cstdint>

#include "orbitank/common/eigen_types.hpp"

namespace orbitank {

struct StatusCounts {
  long ticks = 0;
  long saturated = 0;      ///< kControlSaturated: torque or torque-rate limit active
  long singular = 0;       ///< kControlSingular: singularity-robust inversion active
  long bad_input = 0;      ///< kControlBadInput: non-finite measurement, safe hold
  long tank_empty = 0;     ///< kControlTankEmpty: T at epsilon, variable stiffness off
  long tank_deficit = 0;   ///< kControlTankDeficit: the tank could not pay (passivity not guaranteed)
  long joint_limit = 0;    ///< some joint of the plant beyond [q_lower, q_upper]
  long non_finite = 0;     ///< a non-finite command or TCP error
  int worst_joint = -1;    ///< joint (1-based) that passed its limit furthest (-1: none)
  double worst_joint_excess = 0.0;  ///< how far beyond its limit [rad]
};

/// Counts one tick. q: the plant's joint angles (n); lower/upper: the model's limits.
void CountStatus(std::uint32_t control_status, ConstRefVectorX q, ConstRefVectorX lower,
                 ConstRefVectorX upper, bool non_finite, StatusCounts* c);

}  // namespace orbitank
