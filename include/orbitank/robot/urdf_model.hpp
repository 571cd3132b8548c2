// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The rigid-body layer of a robot: a URDF alone gives a Model, as Pinocchio's buildModel or
// MuJoCo's URDF import do. No YAML sidecar is needed; docs/robot_files.md ("Layers").
//
// What the loader does with the URDF:
//  - Links connected by fixed joints are merged into one body (masses, COMs and inertias are
//    combined with the parallel-axis theorem); every URDF link stays reachable as a named Frame.
//  - The URDF root link (with everything fixed to it) is the base body (body 0).
//    kFixed: bolted to the world at X_W_base = identity. kFloating: a 6-DOF free joint to the
//    world; the base's mass properties are the root link's own <inertial> (it must have mass).
//  - Bodies are numbered depth-first (parent[i] < i); joint j moves body j + 1.
//  - revolute, continuous (no position limits) and prismatic joints are supported; floating and
//    planar joints inside the tree are rejected.
// Gravity is zero (set model.gravity for a ground robot). The Model has no TCP, and there are no
// drives: the plant and the controllers need the sidecar (robot/robot_loader.hpp).
// Every problem throws ConfigError with a message "<file>[:line]: <element>: <problem>".
#include <string>
#include <string_view>

#include "orbitank/model/model.hpp"

namespace orbitank {

/// Loads the rigid-body Model of a URDF file.
Model LoadUrdfModel(const std::string& urdf_path, BaseType base_type = BaseType::kFixed);

/// Same as LoadUrdfModel, from in-memory text; `urdf_name` is used in error messages.
Model LoadUrdfModelFromString(std::string_view urdf, BaseType base_type = BaseType::kFixed,
                              const std::string& urdf_name = "<urdf string>");

}  // namespace orbitank
