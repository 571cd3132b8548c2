#pragma once
// Loading a Robot from a URDF (kinematics, link inertials, limits) plus a YAML sidecar (elastic
// drives, friction, software limits, the base satellite body, TCP and sensor frames, home pose).
// The file formats are described in docs/robot_files.md; docs/adding_a_robot.md walks through
// adding a robot.
//
// What the loader does with the URDF:
//  - Links connected by fixed joints are merged into one body (masses, COMs and inertias are
//    combined with the parallel-axis theorem); every URDF link stays reachable as a named Frame.
//  - The URDF root link (with everything fixed to it) is merged into the base body (body 0, the
//    satellite bus of the YAML) at the mount pose given in the YAML.
//  - Bodies are numbered depth-first (parent[i] < i); joint j moves body j + 1.
//  - revolute, continuous (no position limits) and prismatic joints are supported; floating and
//    planar joints inside the tree are rejected.
// Every problem throws ConfigError with a message "<file>[:line]: <element>: <problem>".
#include <string>
#include <string_view>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank {

/// Loads a robot from a URDF file and its YAML sidecar.
Robot LoadRobot(const std::string& urdf_path, const std::string& yaml_path);

/// Same as LoadRobot, from in-memory text; the names are used in error messages and Robot::source.
Robot LoadRobotFromStrings(std::string_view urdf, std::string_view yaml,
                           const std::string& urdf_name, const std::string& yaml_name);

/// Gravity of the ground-test variant of the built-in robot [m/s^2], world frame.
inline Vector3 StandardGravity() { return Vector3(0.0, 0.0, -9.81); }

/// The built-in CAESAR-like robot (models/caesar_like.urdf + models/caesar_like.yaml, embedded in
/// the library, no path needed). kFloating: the 800 kg free-floating servicer in orbit (no gravity).
/// kFixed: the ground-test variant, base bolted to the world at the identity pose, gravity
/// StandardGravity(); everything else identical.
Robot LoadBuiltinRobot(BaseType base_type = BaseType::kFloating);

/// Turns a robot into its fixed-base variant: the base body is held at X_W_base, gravity_W acts.
/// q and v lose the 7/6 base coordinates (idx_q/idx_v are shifted). No-op on the base type if the
/// robot is already fixed (gravity and pose are still set).
Robot ToFixedBase(Robot robot, const Vector3& gravity_W,
                  const Isometry3& X_W_base = Isometry3::Identity());

}  // namespace orbitank
