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

/// The plant's options: the scenario's plant section with the control rate, the RK4 substeps
/// (plant.rate_hz / controller.rate_hz) and the seed of the scenario.
PlantOptions MakePlantOptions(const Scenario& s);

/// The scenario's controller (controller.type from the registry, with its parameters).
std::unique_ptr<Controller> MakeController(const Scenario& s, const Robot& robot);

}  // namespace orbitank
