// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Loading a Robot = the rigid-body layer of the URDF (robot/urdf_model.hpp: fixed joints merged,
// bodies depth-first, one frame per link) plus what the YAML sidecar adds for the plant and the
// controllers: the elastic drives, friction, software limits, TCP and sensor frames, the home pose,
// and the base: its type, an optional bus body (e.g. the satellite; without 'base.mass' the URDF
// root link alone is the base) and the root link's mount pose on it.
// The file formats are described in docs/robot_files.md; docs/adding_a_robot.md walks through
// adding a robot. A Model without drives (LoadUrdfModel) is enough for the dynamics algorithms;
// Plant and ControlCascade reject a Robot whose drives are missing.
// Every problem throws ConfigError with a message "<file>[:line]: <element>: <problem>".
#include <string>
#include <string_view>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/robot/urdf_model.hpp"

namespace orbitank {

/// Loads a robot from a URDF file and its YAML sidecar.
Robot LoadRobot(const std::string& urdf_path, const std::string& yaml_path);

/// Same as LoadRobot, from in-memory text; the names are used in error messages and Robot::source.
Robot LoadRobotFromStrings(std::string_view urdf, std::string_view yaml,
                           const std::string& urdf_name, const std::string& yaml_name);

/// Throws ConfigError unless every joint has a drive with finite K > 0 and B > 0: what the sidecar
/// adds and the plant and the controllers need beyond the rigid-body Model (a Robot that holds a
/// LoadUrdfModel result has no drives). `who` starts the message ("plant").
void RequireDrives(const Robot& robot, const std::string& who);

/// Gravity of the ground-test variant of the built-in robot [m/s^2], world frame.
inline Vector3 StandardGravity() { return Vector3(0.0, 0.0, -9.81); }

/// The built-in CAESAR-like robot (models/caesar_like.urdf + models/caesar_like.yaml, embedded in
/// the library, no path needed). kFloating: the 800 kg free-floating servicer in orbit (no
/// gravity). kFixed: the ground-test variant, base bolted to the world at the identity pose,
/// gravity StandardGravity(); everything else identical.
Robot LoadBuiltinRobot(BaseType base_type = BaseType::kFloating);

/// Turns a robot into its fixed-base variant: the base body is held at X_W_base, gravity_W acts.
/// q and v lose the 7/6 base coordinates (idx_q/idx_v are shifted). No-op on the base type if the
/// robot is already fixed (gravity and pose are still set).
Robot ToFixedBase(Robot robot, const Vector3& gravity_W,
                  const Isometry3& X_W_base = Isometry3::Identity());

}  // namespace orbitank
