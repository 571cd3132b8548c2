#pragma once
// Internal: the YAML sidecar of a robot (schema in docs/robot_files.md).
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/model/model.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank::detail {

/// A frame given as parent link + offset.
struct SidecarFrame {
  std::string name;
  std::string link;
  Isometry3 X_LF = Isometry3::Identity();
  int line = 0;  ///< line in the YAML file (1-based) for messages
};

struct Sidecar {
  std::string name;                        ///< optional robot name ("" = use the URDF's)
  BaseType base_type = BaseType::kFloating;
  std::string base_name = "base";
  BodyInertia base_inertia;                ///< the satellite bus alone, base frame
  Isometry3 X_base_mount = Isometry3::Identity();  ///< pose of the URDF root link in the base frame
  Vector3 gravity = Vector3::Zero();
  Isometry3 X_W_base = Isometry3::Identity();      ///< fixed base only
  std::vector<std::string> joint_names;    ///< order of all per-joint vectors below
  std::vector<JointDrive> drives;          ///< per joint_names entry
  SidecarFrame tcp;
  std::optional<SidecarFrame> ft_sensor;
  std::optional<std::vector<double>> q_home;  ///< per joint_names entry [rad or m]
};

/// Parses and checks `yaml`; `file` names the source in error messages. Throws ConfigError.
Sidecar ReadSidecar(std::string_view yaml, const std::string& file);

}  // namespace orbitank::detail
