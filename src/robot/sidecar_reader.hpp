#pragma once
// Internal: the YAML sidecar of a robot (schema in docs/robot_files.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"
#include "orbitank/robot/robot.hpp"
#include "rigid_model.hpp"

namespace orbitank::detail {

/// A frame given as parent link + offset.
struct SidecarFrame {
  std::string name;
  std::string link;
  Isometry3 X_LF = Isometry3::Identity();
  int line = 0;  ///< line in the YAML file (1-based) for messages
};

struct Sidecar {
  std::string name;  ///< optional robot name ("" = use the URDF's)
  /// base: type, body name ("base" unless given), the satellite bus alone (mass 0: none), the
  /// mount (pose of the URDF root link in the base frame), gravity, world pose (fixed base only).
  BaseSpec base;
  std::vector<std::string> joint_names;  ///< order of all per-joint vectors below
  std::vector<JointDrive> drives;        ///< per joint_names entry
  SidecarFrame tcp;
  std::optional<SidecarFrame> ft_sensor;
  std::optional<std::vector<double>> q_home;  ///< per joint_names entry [rad or m]
};

/// Parses and checks `yaml`; `file` names the source in error messages. Throws ConfigError.
Sidecar ReadSidecar(std::string_view yaml, const std::string& file);

}  // namespace orbitank::detail
