// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What the runner and the report read from a scenario whose controller is the cascade (the
// default type): its parameters, whether it starts in impedance mode, and the energy tank that
// gates its torques. For another controller type these say "none".
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// The cascade's parameters; nullptr for another controller type.
const CascadeParams* CascadeOf(const Scenario& s);
/// The cascade starts in impedance mode.
bool ImpedanceMode(const Scenario& s);
/// The tank of an impedance-mode cascade with the tank on; nullptr otherwise.
const EnergyTankParams* ActiveTank(const Scenario& s);

}  // namespace orbitank
