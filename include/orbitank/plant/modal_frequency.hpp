// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The stiffest elastic mode of the plant (docs/plant.md, "Step size"): the largest natural
// frequency of the undamped linearization of (1)-(4) at a configuration,
//   diag(M_s(q), B) x_dd + [0 0 0; 0 K -K; 0 -K K] x = 0,   x = [base; q; theta],
// i.e. the generalized eigenproblem K_tot x = omega^2 M_tot x. RK4 with step h resolves a mode
// of frequency omega accurately while omega h stays small (amplitude error per step
// ~ (omega h)^6 / 144, phase error ~ (omega h)^5 / 120); the default 8 kHz gives omega h = 0.4
// on the wrist mode of the built-in arm.
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

/// Largest omega [rad/s] at the joint angles q_joints (n). Setup-time (allocates).
double StiffestModalFrequency(const Robot& robot, ConstRefVectorX q_joints);

/// RK4 substeps per control period so that omega_max * h <= max_omega_h (at least `minimum`).
int SubstepsFor(double omega_max, double control_rate, double max_omega_h, int minimum);

}  // namespace orbitank
