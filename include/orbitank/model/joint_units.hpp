// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// SI units of per-joint quantities, for logs: a revolute joint's coordinate is in rad and its
// effort in Nm, a prismatic joint's in m and N.
#include <string>
#include <vector>

#include "orbitank/model/model.hpp"

namespace orbitank {

enum class JointQuantity { kPosition, kVelocity, kEffort };

/// One unit per arm joint (joint j moves body j + 1).
inline std::vector<std::string> JointUnits(const Model& model, JointQuantity quantity) {
  std::vector<std::string> units;
  for (int j = 0; j < model.njoints; ++j) {
    const bool prismatic =
        model.joint_type[static_cast<std::size_t>(j + 1)] == JointType::kPrismatic;
    switch (quantity) {
      case JointQuantity::kPosition:
        units.push_back(prismatic ? "m" : "rad");
        break;
      case JointQuantity::kVelocity:
        units.push_back(prismatic ? "m/s" : "rad/s");
        break;
      case JointQuantity::kEffort:
        units.push_back(prismatic ? "N" : "Nm");
        break;
    }
  }
  return units;
}

}  // namespace orbitank
