// URDF tree + YAML sidecar -> Robot: the rigid-body Model (rigid_model.hpp) plus drives and frames.
#include "orbitank/robot/robot_loader.hpp"

#include <algorithm>
#include <map>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "rigid_model.hpp"
#include "sidecar_reader.hpp"
#include "urdf_reader.hpp"

namespace orbitank {
namespace {

using detail::Concat;

int AddFrame(Model& model, const detail::SidecarFrame& f, const detail::UrdfTree& tree,
             const std::string& yaml_name, const std::string& urdf_name, const char* key) {
  bool is_link = false;
  for (const detail::UrdfLinkFrame& lf : tree.link_frames) is_link = is_link || lf.link == f.link;
  ORBITANK_THROW_UNLESS(is_link, yaml_name, ":", f.line, ": '", key, ".link' is '", f.link,
                        "', which is not a link of ", urdf_name);
  ORBITANK_THROW_UNLESS(model.FrameIndex(f.name) < 0, yaml_name, ":", f.line, ": '", key,
                        ".name' is '", f.name,
                        "', but a frame of that name already exists (URDF link names are frames)");
  const Frame& link = model.frames[model.FrameIndex(f.link)];
  model.frames.push_back(Frame{f.name, link.body, link.X_BF * f.X_LF});
  return static_cast<int>(model.frames.size()) - 1;
}

// The sidecar's joint list must name exactly the URDF's moving joints; returns name -> index.
std::map<std::string, int> SidecarJointIndex(const detail::UrdfTree& tree,
                                             const detail::Sidecar& side,
                                             const std::string& urdf_name,
                                             const std::string& yaml_name) {
  std::map<std::string, int> yaml_index;
  for (std::size_t i = 0; i < side.joint_names.size(); ++i) {
    yaml_index[side.joint_names[i]] = static_cast<int>(i);
  }
  for (std::size_t i = 1; i < tree.bodies.size(); ++i) {
    const std::string& jn = tree.bodies[i].joint_name;
    ORBITANK_THROW_UNLESS(yaml_index.count(jn) != 0, yaml_name, ": 'joints.names' does not list "
                          "joint '", jn, "' of ", urdf_name, " (every revolute, continuous and "
                          "prismatic joint needs drive parameters)");
  }
  for (const std::string& jn : side.joint_names) {
    bool found = false;
    for (std::size_t i = 1; i < tree.bodies.size(); ++i) {
      found = found || tree.bodies[i].joint_name == jn;
    }
    ORBITANK_THROW_UNLESS(found, yaml_name, ": 'joints.names' lists '", jn,
                          "', which is not a moving joint of ", urdf_name);
  }
  return yaml_index;
}

// The sidecar's base: a bus body, the root link's mount pose, gravity and world pose.
detail::BaseSpec SidecarBase(const detail::Sidecar& side, const std::string& yaml_name) {
  detail::BaseSpec base = side.base;
  base.mass_hint = Concat(", and ", yaml_name, " gives no 'base.mass'");
  return base;
}

// Home pose, in model joint order.
VectorX HomePose(const Model& m, const detail::Sidecar& side,
                 const std::map<std::string, int>& yaml_index, const std::string& yaml_name) {
  VectorX q_home = VectorX::Zero(m.njoints);
  for (int j = 0; j < m.njoints; ++j) {
    if (!side.q_home) {
      q_home[j] = std::clamp(0.0, m.q_lower[j], m.q_upper[j]);
      continue;
    }
    q_home[j] = (*side.q_home)[yaml_index.at(m.joint_names[j])];
    ORBITANK_THROW_UNLESS(q_home[j] >= m.q_lower[j] && q_home[j] <= m.q_upper[j], yaml_name,
                          ": 'q_home' of joint '", m.joint_names[j], "' is ", q_home[j],
                          ", outside the URDF limits [", m.q_lower[j], ", ", m.q_upper[j], "]");
  }
  return q_home;
}

}  // namespace

Robot LoadRobotFromStrings(std::string_view urdf, std::string_view yaml,
                           const std::string& urdf_name, const std::string& yaml_name) {
  const detail::UrdfTree tree = detail::ReadUrdf(urdf, urdf_name);
  const detail::Sidecar side = detail::ReadSidecar(yaml, yaml_name);
  const std::map<std::string, int> yaml_index =
      SidecarJointIndex(tree, side, urdf_name, yaml_name);

  // Rigid-body layer (the same as LoadUrdfModel, with the sidecar's base).
  Robot robot;
  robot.name = side.name.empty() ? tree.robot_name : side.name;
  robot.source = Concat(urdf_name, " + ", yaml_name);
  robot.model = detail::BuildRigidModel(tree, SidecarBase(side, yaml_name), robot.name, urdf_name);
  Model& m = robot.model;

  // What the plant and the controllers need: drives, TCP, sensors, home pose.
  robot.drives.resize(m.njoints);
  for (int j = 0; j < m.njoints; ++j) {
    robot.drives[j] = side.drives[yaml_index.at(m.joint_names[j])];
    ORBITANK_THROW_UNLESS(robot.drives[j].soft_velocity_limit <= m.velocity_limit[j], yaml_name,
                          ": 'joints.soft_velocity_limit' of joint '", m.joint_names[j], "' is ",
                          robot.drives[j].soft_velocity_limit,
                          ", above the URDF velocity limit ", m.velocity_limit[j]);
  }
  m.tcp_frame = AddFrame(m, side.tcp, tree, yaml_name, urdf_name, "tcp");
  if (side.ft_sensor) {
    robot.ft_sensor_frame = AddFrame(m, *side.ft_sensor, tree, yaml_name, urdf_name, "ft_sensor");
  }
  robot.q_home = HomePose(m, side, yaml_index, yaml_name);

  try {
    m.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(Concat(robot.source, ": ", e.what()));
  }
  return robot;
}

Robot LoadRobot(const std::string& urdf_path, const std::string& yaml_path) {
  const std::string urdf = detail::ReadTextFile(urdf_path, "URDF");
  const std::string yaml = detail::ReadTextFile(yaml_path, "robot YAML");
  return LoadRobotFromStrings(urdf, yaml, urdf_path, yaml_path);
}

Robot LoadBuiltinRobot(BaseType base_type) {
  static constexpr const char* kUrdf = "models/caesar_like.urdf";
  static constexpr const char* kYaml = "models/caesar_like.yaml";
  const auto urdf = EmbeddedFile(kUrdf);
  const auto yaml = EmbeddedFile(kYaml);
  ORBITANK_THROW_UNLESS(urdf && yaml, "the built-in robot files ", kUrdf, " and ", kYaml,
                        " are not embedded in this build");
  Robot robot = LoadRobotFromStrings(*urdf, *yaml, Concat("<built-in> ", kUrdf),
                                     Concat("<built-in> ", kYaml));
  if (base_type == BaseType::kFixed) robot = ToFixedBase(std::move(robot), StandardGravity());
  return robot;
}

Robot ToFixedBase(Robot robot, const Vector3& gravity_W, const Isometry3& X_W_base) {
  Model& m = robot.model;
  if (m.floating()) {
    m.base_type = BaseType::kFixed;
    for (int i = 1; i < m.nbodies; ++i) {
      m.idx_q[i] -= 7;
      m.idx_v[i] -= 6;
    }
    m.nq = m.njoints;
    m.nv = m.njoints;
  }
  m.gravity = gravity_W;
  m.X_W_base = X_W_base;
  m.Validate();
  return robot;
}

}  // namespace orbitank
