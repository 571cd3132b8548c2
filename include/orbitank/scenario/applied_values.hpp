// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a run's plant and controller were built with, read back from the built objects rather
// than from the scenario: the proof that a varied key reached the simulation (a campaign tests
// the sample statistics of these, docs/campaigns.md#proof). Ratios are plant / nominal robot.
#include <string>
#include <utility>
#include <vector>

#include "orbitank/interface/controller.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

/// The names AppliedValues returns, always all of them in this order (NaN where not defined).
const std::vector<std::string>& AppliedValueNames();

/// Each named by the scenario key it reads back (its path in docs/scenarios.md): the
/// perturbation scales as mass-weighted ratios of the links (and the base) and means over the
/// joints of stiffness, motor inertia and Coulomb friction; plant.rate_hz as the plant runs it
/// (after max_omega_h); the sensor options; the first wall's stiffness and the first scripted
/// wrench's start and force; the cascade's mode (the index of its name: 0 impedance, 1
/// position) and tank parameters (NaN for another controller).
std::vector<std::pair<std::string, double>> AppliedValues(const Robot& nominal, const Plant& plant,
                                                          const Controller& controller);

}  // namespace orbitank
