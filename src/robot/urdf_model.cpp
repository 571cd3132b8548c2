// URDF tree -> rigid-body Model (the layer that needs no sidecar).
#include "orbitank/robot/urdf_model.hpp"

#include <fstream>
#include <sstream>

#include "inertia_math.hpp"
#include "orbitank/common/error.hpp"
#include "rigid_model.hpp"

namespace orbitank {
namespace detail {

std::string ReadTextFile(const std::string& path, const char* what) {
  std::ifstream in(path, std::ios::binary);
  ORBITANK_THROW_UNLESS(in.good(), path, ": cannot open the ", what,
                        " file (missing or unreadable)");
  std::ostringstream os;
  os << in.rdbuf();
  return os.str();
}

namespace {

void ResizePerBody(Model& m) {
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
}

// Body 0 = the bus (if any) + the URDF root link (and its fixed children) at its mount pose.
BodyInertia BaseInertia(const UrdfTree& tree, const BaseSpec& base) {
  InertiaAccumulator acc;
  acc.Add(base.bus);
  acc.Add(TransformInertia(base.X_base_root, tree.bodies[0].inertia));
  return acc.Result();
}

void AddLinkFrames(const UrdfTree& tree, const Isometry3& X_base_root, const std::string& source,
                   Model& m) {
  for (const UrdfLinkFrame& lf : tree.link_frames) {
    ORBITANK_THROW_UNLESS(m.FrameIndex(lf.link) < 0, source, ": link '", lf.link,
                          "' has the name of another frame");
    const Isometry3 X_BL = lf.body == 0 ? Isometry3(X_base_root * lf.X_BL) : lf.X_BL;
    m.frames.push_back(Frame{lf.link, lf.body, X_BL});
  }
  if (m.FrameIndex(m.body_names[0]) < 0) {
    m.frames.push_back(Frame{m.body_names[0], 0, Isometry3::Identity()});
  }
}

}  // namespace

Model BuildRigidModel(const UrdfTree& tree, const BaseSpec& base, const std::string& model_name,
                      const std::string& source) {
  Model m;
  m.name = model_name;
  m.base_type = base.type;
  m.nbodies = static_cast<int>(tree.bodies.size());
  m.njoints = m.nbodies - 1;
  m.nq = m.njoints + m.joint_q_offset();
  m.nv = m.njoints + m.joint_v_offset();
  m.gravity = base.gravity;
  m.X_W_base = base.X_W_base;
  ResizePerBody(m);

  m.body_names[0] = base.name.empty() ? tree.bodies[0].name : base.name;
  m.parent[0] = -1;
  m.inertia[0] = BaseInertia(tree, base);
  if (m.floating()) {
    ORBITANK_THROW_UNLESS(m.inertia[0].mass > 0.0, source, ": the floating base has no mass: "
                          "the URDF root link '", tree.bodies[0].name, "' and the links fixed to "
                          "it have no <inertial>", base.mass_hint);
  }
  for (int i = 1; i < m.nbodies; ++i) {
    const UrdfBody& b = tree.bodies[i];
    m.body_names[i] = b.name;
    m.parent[i] = b.parent;
    m.joint_type[i] = b.joint_type;
    m.axis[i] = b.axis;
    m.X_PJ[i] = b.parent == 0 ? Isometry3(base.X_base_root * b.X_PJ) : b.X_PJ;
    m.inertia[i] = b.inertia;
    const int j = i - 1;
    m.idx_q[i] = m.joint_q_offset() + j;
    m.idx_v[i] = m.joint_v_offset() + j;
    m.joint_names[j] = b.joint_name;
    m.q_lower[j] = b.lower;
    m.q_upper[j] = b.upper;
    m.velocity_limit[j] = b.velocity;
    m.effort_limit[j] = b.effort;
  }
  AddLinkFrames(tree, base.X_base_root, source, m);
  return m;
}

}  // namespace detail

Model LoadUrdfModelFromString(std::string_view urdf, BaseType base_type,
                              const std::string& urdf_name) {
  const detail::UrdfTree tree = detail::ReadUrdf(urdf, urdf_name);
  detail::BaseSpec base;
  base.type = base_type;
  Model m = detail::BuildRigidModel(tree, base, tree.robot_name, urdf_name);
  try {
    m.Validate();
  } catch (const ConfigError& e) {
    throw ConfigError(detail::Concat(urdf_name, ": ", e.what()));
  }
  return m;
}

Model LoadUrdfModel(const std::string& urdf_path, BaseType base_type) {
  return LoadUrdfModelFromString(detail::ReadTextFile(urdf_path, "URDF"), base_type, urdf_path);
}

}  // namespace orbitank
