// URDF tree + YAML sidecar -> Robot (Model + drives + frames).
#include "orbitank/robot/robot_loader.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>

#include "inertia_math.hpp"
#include "orbitank/common/embedded_files.hpp"
#include "orbitank/common/error.hpp"
#include "sidecar_reader.hpp"
#include "urdf_reader.hpp"

namespace orbitank {
namespace {

using detail::Concat;

std::string ReadFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  ORBITANK_THROW_UNLESS(in.good(), path, ": cannot open the ", what, " file (missing or unreadable)");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

int AddFrame(Model& model, const detail::SidecarFrame& f,
             const std::map<std::string, const detail::UrdfLinkFrame*>& links,
             const std::map<std::string, int>& link_body, const std::string& yaml_name,
             const std::string& urdf_name, const char* key) {
  auto it = links.find(f.link);
  ORBITANK_THROW_UNLESS(it != links.end(), yaml_name, ":", f.line, ": '", key, ".link' is '",
                        f.link, "', which is not a link of ", urdf_name);
  ORBITANK_THROW_UNLESS(model.FrameIndex(f.name) < 0, yaml_name, ":", f.line, ": '", key,
                        ".name' is '", f.name,
                        "', but a frame of that name already exists (URDF link names are frames)");
  Frame frame;
  frame.name = f.name;
  frame.body = link_body.at(f.link);
  frame.X_BF = it->second->X_BL * f.X_LF;
  model.frames.push_back(frame);
  return static_cast<int>(model.frames.size()) - 1;
}

}  // namespace

Robot LoadRobotFromStrings(std::string_view urdf, std::string_view yaml,
                           const std::string& urdf_name, const std::string& yaml_name) {
  const detail::UrdfTree tree = detail::ReadUrdf(urdf, urdf_name);
  const detail::Sidecar side = detail::ReadSidecar(yaml, yaml_name);

  Robot robot;
  robot.name = side.name.empty() ? tree.robot_name : side.name;
  robot.source = Concat(urdf_name, " + ", yaml_name);
  Model& m = robot.model;
  m.name = robot.name;
  m.base_type = side.base_type;
  m.nbodies = static_cast<int>(tree.bodies.size());
  m.njoints = m.nbodies - 1;
  m.nq = m.njoints + m.joint_q_offset();
  m.nv = m.njoints + m.joint_v_offset();
  m.gravity = side.gravity;
  m.X_W_base = side.X_W_base;

  // The sidecar's joint list must name exactly the URDF's moving joints.
  std::map<std::string, int> yaml_index;  // joint name -> index in the sidecar lists
  for (std::size_t i = 0; i < side.joint_names.size(); ++i) {
    yaml_index[side.joint_names[i]] = static_cast<int>(i);
  }
  for (int i = 1; i < m.nbodies; ++i) {
    const std::string& jn = tree.bodies[i].joint_name;
    ORBITANK_THROW_UNLESS(yaml_index.count(jn) != 0, yaml_name, ": 'joints.names' does not list "
                          "joint '", jn, "' of ", urdf_name, " (every revolute, continuous and "
                          "prismatic joint needs drive parameters)");
  }
  for (const std::string& jn : side.joint_names) {
    bool found = false;
    for (int i = 1; i < m.nbodies; ++i) found = found || tree.bodies[i].joint_name == jn;
    ORBITANK_THROW_UNLESS(found, yaml_name, ": 'joints.names' lists '", jn,
                          "', which is not a moving joint of ", urdf_name);
  }

  // Bodies. Body 0 = satellite bus + URDF root link (and its fixed children) at the mount pose.
  const Isometry3& X_base_root = side.X_base_mount;
  m.body_names.resize(m.nbodies);
  m.parent.resize(m.nbodies);
  m.joint_type.resize(m.nbodies, JointType::kRevolute);
  m.axis.resize(m.nbodies, Vector3::UnitZ());
  m.X_PJ.resize(m.nbodies, Isometry3::Identity());
  m.inertia.resize(m.nbodies);
  m.idx_q.resize(m.nbodies, -1);
  m.idx_v.resize(m.nbodies, -1);
  m.joint_names.resize(m.njoints);
  m.q_lower.resize(m.njoints);
  m.q_upper.resize(m.njoints);
  m.velocity_limit.resize(m.njoints);
  m.effort_limit.resize(m.njoints);
  robot.drives.resize(m.njoints);
  for (int i = 0; i < m.nbodies; ++i) {
    const detail::UrdfBody& b = tree.bodies[i];
    if (i == 0) {
      m.body_names[0] = side.base_name;
      m.parent[0] = -1;
      detail::InertiaAccumulator acc;
      acc.Add(side.base_inertia);
      acc.Add(detail::TransformInertia(X_base_root, b.inertia));
      m.inertia[0] = acc.Result();
      continue;
    }
    m.body_names[i] = b.name;
    m.parent[i] = b.parent;
    m.joint_type[i] = b.joint_type;
    m.axis[i] = b.axis;
    m.X_PJ[i] = b.parent == 0 ? Isometry3(X_base_root * b.X_PJ) : b.X_PJ;
    m.inertia[i] = b.inertia;
    const int j = i - 1;
    m.idx_q[i] = m.joint_q_offset() + j;
    m.idx_v[i] = m.joint_v_offset() + j;
    m.joint_names[j] = b.joint_name;
    m.q_lower[j] = b.lower;
    m.q_upper[j] = b.upper;
    m.velocity_limit[j] = b.velocity;
    m.effort_limit[j] = b.effort;
    robot.drives[j] = side.drives[yaml_index.at(b.joint_name)];
    ORBITANK_THROW_UNLESS(robot.drives[j].soft_velocity_limit <= b.velocity, yaml_name,
                          ": 'joints.soft_velocity_limit' of joint '", b.joint_name, "' is ",
                          robot.drives[j].soft_velocity_limit,
                          ", above the URDF velocity limit ", b.velocity);
  }
  if (m.floating()) {
    ORBITANK_THROW_UNLESS(m.inertia[0].mass > 0.0, yaml_name,
                          ": 'base.mass' must be > 0 for a floating base");
  }

  // Frames: every URDF link (the root link's frame moves to the mount pose), then TCP, F/T sensor.
  std::map<std::string, const detail::UrdfLinkFrame*> links;
  std::map<std::string, int> link_body;
  std::vector<detail::UrdfLinkFrame> moved = tree.link_frames;
  for (detail::UrdfLinkFrame& lf : moved) {
    if (lf.body == 0) lf.X_BL = X_base_root * lf.X_BL;
    links[lf.link] = &lf;
    link_body[lf.link] = lf.body;
  }
  for (const detail::UrdfLinkFrame& lf : moved) {
    ORBITANK_THROW_UNLESS(m.FrameIndex(lf.link) < 0, urdf_name, ": link '", lf.link,
                          "' has the name of another frame");
    m.frames.push_back(Frame{lf.link, lf.body, lf.X_BL});
  }
  if (m.FrameIndex(side.base_name) < 0) {
    m.frames.push_back(Frame{side.base_name, 0, Isometry3::Identity()});
  }
  m.tcp_frame = AddFrame(m, side.tcp, links, link_body, yaml_name, urdf_name, "tcp");
  if (side.ft_sensor) {
    robot.ft_sensor_frame =
        AddFrame(m, *side.ft_sensor, links, link_body, yaml_name, urdf_name, "ft_sensor");
  }

  // Home pose, in model joint order.
  robot.q_home = VectorX::Zero(m.njoints);
  if (side.q_home) {
    for (int j = 0; j < m.njoints; ++j) {
      robot.q_home[j] = (*side.q_home)[yaml_index.at(m.joint_names[j])];
      ORBITANK_THROW_UNLESS(robot.q_home[j] >= m.q_lower[j] && robot.q_home[j] <= m.q_upper[j],
                            yaml_name, ": 'q_home' of joint '", m.joint_names[j], "' is ",
                            robot.q_home[j], ", outside the URDF limits [", m.q_lower[j], ", ",
                            m.q_upper[j], "]");
    }
  } else {
    for (int j = 0; j < m.njoints; ++j) {
      robot.q_home[j] = std::clamp(0.0, m.q_lower[j], m.q_upper[j]);
    }
  }

  try {
    m.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(Concat(robot.source, ": ", e.what()));
  }
  return robot;
}

Robot LoadRobot(const std::string& urdf_path, const std::string& yaml_path) {
  const std::string urdf = ReadFile(urdf_path, "URDF");
  const std::string yaml = ReadFile(yaml_path, "robot YAML");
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
