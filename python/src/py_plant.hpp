#pragma once
// Building a Plant from a scenario's keys, as the scenario runner does (shared by the Plant class,
// the rollouts and the scenario loop).
#include <memory>
#include <set>
#include <string>

#include "orbitank/plant/plant.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank::python {

/// The plant of scenario `s` for `robot` (nominal; s.perturbation applied to the plant's copy),
/// reset to rest at robot.q_home. ConfigError on bad values.
std::unique_ptr<Plant> MakePlant(const Robot& robot, const Scenario& s);

/// The top-level scenario keys a plant config may hold.
const std::set<std::string>& PlantKeys();

}  // namespace orbitank::python
