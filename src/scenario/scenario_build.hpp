#pragma once
// Internal: builds the robot, the plant options and the controller from a scenario. Used by the
// runner; not installed.
#include <memory>
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/plant/plant_options.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// "<scenario file>: <key>", the prefix of every configuration error.
std::string Key(const Scenario& s, const std::string& key);

/// A model path relative to the scenario file's folder.
std::string ResolvePath(const Scenario& s, const std::string& file);

/// Random per-link / per-joint factors in [1-r, 1+r] applied to the plant's copy of the robot.
void ApplyRandomPerturbation(const Scenario& s, Robot* robot);

PlantOptions MakePlantOptions(const Scenario& s, const Robot& robot, const Isometry3& X_tcp0);

/// The scenario's controller (controller.type from the registry, with its parameters).
std::unique_ptr<Controller> MakeController(const Scenario& s, const Robot& robot);

}  // namespace orbitank
