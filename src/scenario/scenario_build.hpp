#pragma once
// Internal: builds the library's parameter structs (plant options, cascade parameters) and the
// robot from a scenario. Used by the runner; not installed.
#include <string>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant_options.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

/// "<scenario file>: <key>", the prefix of every configuration error.
std::string Key(const Scenario& s, const std::string& key);

/// A model path relative to the scenario file's folder.
std::string ResolvePath(const Scenario& s, const std::string& file);

/// A per-joint list as a vector; throws unless it has n values.
VectorX PerJoint(const Scenario& s, const std::string& key, const std::vector<double>& v, int n);

/// Optional per-joint list: empty stays empty.
VectorX PerJointOptional(const Scenario& s, const std::string& key, const std::vector<double>& v,
                         int n);

/// Random per-link / per-joint factors in [1-r, 1+r] applied to the plant's copy of the robot.
void ApplyRandomPerturbation(const Scenario& s, Robot* robot);

PlantOptions MakePlantOptions(const Scenario& s, const Robot& robot, const Isometry3& X_tcp0);

CascadeParams MakeCascadeParams(const Scenario& s, int n);

}  // namespace orbitank
