// YAML sidecar -> Sidecar (schema: docs/robot_files.md). Unknown keys are errors everywhere.
#include "sidecar_reader.hpp"

#include <yaml-cpp/yaml.h>

#include <cmath>
#include <initializer_list>
#include <set>

#include "inertia_math.hpp"
#include "orbitank/common/error.hpp"

namespace orbitank::detail {
namespace {

class Reader {
 public:
  explicit Reader(const std::string& file) : file_(file) {}

  std::string At(const YAML::Node& n) const {
    const int line = n.Mark().line;
    return line >= 0 ? Concat(file_, ":", line + 1) : file_;
  }

  void ExpectMap(const YAML::Node& n, const std::string& path) const {
    ORBITANK_THROW_UNLESS(n.IsMap(), At(n), ": '", path, "' must be a mapping (key: value)");
  }

  void CheckKeys(const YAML::Node& map, const std::string& path,
                 std::initializer_list<const char*> allowed) const {
    ExpectMap(map, path);
    std::set<std::string> seen;
    for (const auto& kv : map) {
      ORBITANK_THROW_UNLESS(kv.first.IsScalar(), At(kv.first), ": '", path,
                            "' has a key that is not a plain name");
      const std::string key = kv.first.as<std::string>();
      ORBITANK_THROW_UNLESS(seen.insert(key).second, At(kv.first), ": key '", key,
                            "' appears twice in '", path, "'");
      bool ok = false;
      std::string list;
      for (const char* a : allowed) {
        ok = ok || key == a;
        list += (list.empty() ? "" : ", ") + std::string(a);
      }
      ORBITANK_THROW_UNLESS(ok, At(kv.first), ": unknown key '", key, "' in '", path,
                            "' (allowed: ", list, ")");
    }
  }

  YAML::Node Require(const YAML::Node& map, const std::string& path, const char* key) const {
    const YAML::Node n = map[key];
    ORBITANK_THROW_UNLESS(n.IsDefined() && !n.IsNull(), At(map), ": '", path,
                          "' is missing the required key '", key, "'");
    return n;
  }

  double Number(const YAML::Node& n, const std::string& path) const {
    ORBITANK_THROW_UNLESS(n.IsScalar(), At(n), ": '", path, "' must be a number");
    double x = 0.0;
    try {
      x = n.as<double>();
    } catch (const YAML::Exception&) {
      throw ConfigError(Concat(At(n), ": '", path, "': '", n.Scalar(), "' is not a number"));
    }
    ORBITANK_THROW_UNLESS(std::isfinite(x), At(n), ": '", path, "' must be finite");
    return x;
  }

  std::string String(const YAML::Node& n, const std::string& path) const {
    ORBITANK_THROW_UNLESS(n.IsScalar() && !n.Scalar().empty(), At(n), ": '", path,
                          "' must be a non-empty string");
    return n.Scalar();
  }

  std::vector<double> Numbers(const YAML::Node& n, const std::string& path,
                              std::size_t expected) const {
    ORBITANK_THROW_UNLESS(n.IsSequence(), At(n), ": '", path, "' must be a list of ", expected,
                          " numbers");
    ORBITANK_THROW_UNLESS(n.size() == expected, At(n), ": '", path, "' has ", n.size(),
                          " entries, expected ", expected, " (wrong vector size)");
    std::vector<double> out;
    for (std::size_t i = 0; i < n.size(); ++i) {
      out.push_back(Number(n[i], Concat(path, "[", i, "]")));
    }
    return out;
  }

  Vector3 Vec3(const YAML::Node& n, const std::string& path) const {
    const std::vector<double> v = Numbers(n, path, 3);
    return Vector3(v[0], v[1], v[2]);
  }

  /// A per-joint value: one number for all joints, or a list with one entry per joint.
  std::vector<double> PerJoint(const YAML::Node& n, const std::string& path,
                               std::size_t count) const {
    if (n.IsScalar()) return std::vector<double>(count, Number(n, path));
    ORBITANK_THROW_UNLESS(n.IsSequence(), At(n), ": '", path,
                          "' must be a number or a list with one number per joint");
    ORBITANK_THROW_UNLESS(n.size() == count, At(n), ": '", path, "' has ", n.size(),
                          " entries, but 'joints.names' lists ", count,
                          " joints (wrong vector size)");
    return Numbers(n, path, count);
  }

  /// Pose {xyz: [..], rpy: [..]} (both optional, default zero).
  Isometry3 Pose(const YAML::Node& n, const std::string& path) const {
    CheckKeys(n, path, {"xyz", "rpy"});
    Vector3 xyz = Vector3::Zero(), rpy = Vector3::Zero();
    if (n["xyz"]) xyz = Vec3(n["xyz"], path + ".xyz");
    if (n["rpy"]) rpy = Vec3(n["rpy"], path + ".rpy");
    return PoseFromXyzRpy(xyz, rpy);
  }

  /// 3 numbers (principal/diagonal moments) or a 3x3 nested list.
  Matrix3 Inertia(const YAML::Node& n, const std::string& path) const {
    ORBITANK_THROW_UNLESS(n.IsSequence() && n.size() == 3, At(n), ": '", path,
                          "' must be [Ixx, Iyy, Izz] or a 3x3 list [[..], [..], [..]]");
    Matrix3 I = Matrix3::Zero();
    if (n[0].IsScalar()) {
      I.diagonal() = Vec3(n, path);
    } else {
      for (int r = 0; r < 3; ++r) I.row(r) = Vec3(n[r], Concat(path, "[", r, "]")).transpose();
    }
    const std::string problem = InertiaProblem(I);
    ORBITANK_THROW_UNLESS(problem.empty(), At(n), ": '", path, "': ", problem);
    return I;
  }

  SidecarFrame Frame(const YAML::Node& n, const std::string& path,
                     const std::string& default_name) const {
    CheckKeys(n, path, {"name", "link", "xyz", "rpy"});
    SidecarFrame f;
    f.line = n.Mark().line + 1;
    f.name = n["name"] ? String(n["name"], path + ".name") : default_name;
    f.link = String(Require(n, path, "link"), path + ".link");
    Vector3 xyz = Vector3::Zero(), rpy = Vector3::Zero();
    if (n["xyz"]) xyz = Vec3(n["xyz"], path + ".xyz");
    if (n["rpy"]) rpy = Vec3(n["rpy"], path + ".rpy");
    f.X_LF = PoseFromXyzRpy(xyz, rpy);
    return f;
  }

 private:
  const std::string& file_;
};

// Element i of a per-joint list node (for the line number), or the node itself for a scalar.
YAML::Node ElementOf(const YAML::Node& n, std::size_t i) { return n.IsSequence() ? n[i] : n; }

void ReadBase(const Reader& r, const YAML::Node& base, Sidecar& s) {
  r.CheckKeys(base, "base",
              {"type", "name", "mass", "com", "inertia", "mount", "gravity", "world_pose"});
  const YAML::Node type = r.Require(base, "base", "type");
  const std::string t = r.String(type, "base.type");
  ORBITANK_THROW_UNLESS(t == "floating" || t == "fixed", r.At(type), ": 'base.type' is '", t,
                        "', expected floating or fixed");
  s.base.type = t == "floating" ? BaseType::kFloating : BaseType::kFixed;
  s.base.name = base["name"] ? r.String(base["name"], "base.name") : "base";
  const bool floating = s.base.type == BaseType::kFloating;
  // The bus is optional: without 'mass' the URDF root link alone is the base body.
  if (const YAML::Node m = base["mass"]) {
    s.base.bus.mass = r.Number(m, "base.mass");
    ORBITANK_THROW_UNLESS(s.base.bus.mass > 0.0, r.At(m), ": 'base.mass' is ",
                          s.base.bus.mass, ", must be > 0");
  }
  if ((floating && base["mass"]) || base["inertia"]) {
    s.base.bus.inertia_com = r.Inertia(r.Require(base, "base", "inertia"), "base.inertia");
  }
  ORBITANK_THROW_UNLESS(!base["inertia"] || base["mass"], r.At(base["inertia"]),
                        ": 'base.inertia' is given without 'base.mass'");
  if (base["com"]) s.base.bus.com = r.Vec3(base["com"], "base.com");
  if (base["mount"]) s.base.X_base_root = r.Pose(base["mount"], "base.mount");
  if (base["gravity"]) s.base.gravity = r.Vec3(base["gravity"], "base.gravity");
  if (base["world_pose"]) {
    ORBITANK_THROW_UNLESS(!floating, r.At(base["world_pose"]),
                          ": 'base.world_pose' is only allowed with 'type: fixed' (a floating "
                          "base starts where the initial q puts it)");
    s.base.X_W_base = r.Pose(base["world_pose"], "base.world_pose");
  }
}

// joints.friction: the kind per joint and the per-joint friction fields, each read by field.
template <class Field>
void ReadFriction(const Reader& r, const YAML::Node& fr, Sidecar& s, const Field& field) {
  const std::size_t n = s.drives.size();
  const auto positive = [](double x, const JointDrive&) { return x > 0.0; };
  const auto non_negative = [](double x, const JointDrive&) { return x >= 0.0; };
  r.CheckKeys(fr, "joints.friction",
              {"kind", "coulomb", "stiction", "viscous", "stribeck_velocity", "lugre_sigma0",
               "lugre_sigma1"});
  if (const YAML::Node kind = fr["kind"]) {
    ORBITANK_THROW_UNLESS(kind.IsScalar() || (kind.IsSequence() && kind.size() == n), r.At(kind),
                          ": 'joints.friction.kind' must be stribeck, lugre, or a "
                          "list with one of them per joint (",
                          n, " entries; wrong vector size)");
    for (std::size_t i = 0; i < n; ++i) {
      const YAML::Node k = ElementOf(kind, i);
      const std::string v = r.String(k, "joints.friction.kind");
      ORBITANK_THROW_UNLESS(v == "stribeck" || v == "lugre", r.At(k),
                            ": 'joints.friction.kind' is '", v, "', expected stribeck or lugre");
      s.drives[i].friction.kind =
          v == "stribeck" ? FrictionParams::Kind::kStribeck : FrictionParams::Kind::kLuGre;
    }
  }
  const std::string p = "joints.friction.";
  field(
      fr, p, "coulomb", false, [](JointDrive& d, double x) { d.friction.coulomb = x; },
      non_negative, "the Coulomb friction must be >= 0");
  // Stiction defaults to the Coulomb level (no Stribeck hump) if omitted.
  if (!fr["stiction"]) {
    for (auto& d : s.drives) d.friction.stiction = d.friction.coulomb;
  }
  field(
      fr, p, "stiction", false, [](JointDrive& d, double x) { d.friction.stiction = x; },
      [](double x, const JointDrive& d) { return x >= d.friction.coulomb; },
      "the stiction (breakaway) torque must be >= the Coulomb torque");
  field(
      fr, p, "viscous", false, [](JointDrive& d, double x) { d.friction.viscous = x; },
      non_negative, "the viscous friction must be >= 0");
  field(
      fr, p, "stribeck_velocity", false,
      [](JointDrive& d, double x) { d.friction.stribeck_velocity = x; }, positive,
      "the Stribeck velocity must be > 0");
  field(
      fr, p, "lugre_sigma0", false, [](JointDrive& d, double x) { d.friction.lugre_sigma0 = x; },
      positive, "the LuGre bristle stiffness must be > 0");
  field(
      fr, p, "lugre_sigma1", false, [](JointDrive& d, double x) { d.friction.lugre_sigma1 = x; },
      non_negative, "the LuGre bristle damping must be >= 0");
}

void ReadJoints(const Reader& r, const YAML::Node& joints, Sidecar& s) {
  r.CheckKeys(joints, "joints",
              {"names", "gear_ratio", "stiffness", "motor_inertia", "joint_damping",
               "max_motor_torque", "max_torque_rate", "soft_velocity_limit", "friction"});
  const YAML::Node names = r.Require(joints, "joints", "names");
  ORBITANK_THROW_UNLESS(names.IsSequence() && names.size() > 0, r.At(names),
                        ": 'joints.names' must be a non-empty list of URDF joint names");
  std::set<std::string> seen;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string n = r.String(names[i], Concat("joints.names[", i, "]"));
    ORBITANK_THROW_UNLESS(seen.insert(n).second, r.At(names[i]), ": 'joints.names' lists '", n,
                          "' twice");
    s.joint_names.push_back(n);
  }
  const std::size_t n = s.joint_names.size();
  s.drives.assign(n, JointDrive{});

  // Reads one per-joint field into the drives and checks it with `ok` (message `rule`).
  auto field = [&](const YAML::Node& map, const std::string& prefix, const char* key, bool required,
                   auto setter, auto ok, const char* rule) {
    const YAML::Node node = map[key];
    const std::string path = prefix + key;
    if (!node) {
      ORBITANK_THROW_UNLESS(!required, r.At(map), ": '", prefix.substr(0, prefix.size() - 1),
                            "' is missing the required key '", key, "'");
      return;
    }
    const std::vector<double> values = r.PerJoint(node, path, n);
    for (std::size_t i = 0; i < n; ++i) {
      ORBITANK_THROW_UNLESS(ok(values[i], s.drives[i]), r.At(ElementOf(node, i)), ": '", path,
                            node.IsSequence() ? Concat("[", i, "]") : std::string(), "' (joint '",
                            s.joint_names[i], "') is ", values[i], ": ", rule);
      setter(s.drives[i], values[i]);
    }
  };
  auto positive = [](double x, const JointDrive&) { return x > 0.0; };
  auto non_negative = [](double x, const JointDrive&) { return x >= 0.0; };

  field(
      joints, "joints.", "gear_ratio", false, [](JointDrive& d, double x) { d.gear_ratio = x; },
      positive, "the gear ratio must be > 0");
  field(
      joints, "joints.", "stiffness", true, [](JointDrive& d, double x) { d.stiffness = x; },
      positive, "the joint stiffness K must be > 0 (negative or zero stiffness)");
  field(
      joints, "joints.", "motor_inertia", true,
      [](JointDrive& d, double x) { d.motor_inertia = x; }, positive,
      "the reflected motor inertia B must be > 0");
  field(
      joints, "joints.", "joint_damping", false,
      [](JointDrive& d, double x) { d.joint_damping = x; }, non_negative,
      "the joint damping must be >= 0");
  field(
      joints, "joints.", "max_motor_torque", false,
      [](JointDrive& d, double x) { d.max_motor_torque = x; }, positive,
      "the motor torque limit must be > 0");
  field(
      joints, "joints.", "max_torque_rate", false,
      [](JointDrive& d, double x) { d.max_torque_rate = x; }, positive,
      "the torque rate limit must be > 0");
  field(
      joints, "joints.", "soft_velocity_limit", false,
      [](JointDrive& d, double x) { d.soft_velocity_limit = x; }, positive,
      "the software velocity limit must be > 0");

  if (const YAML::Node fr = joints["friction"]) {
    ReadFriction(r, fr, s, field);
  } else {
    for (auto& d : s.drives) d.friction = FrictionParams{};
  }
}

}  // namespace

Sidecar ReadSidecar(std::string_view yaml, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(std::string(yaml));
  } catch (const YAML::Exception& e) {
    throw ConfigError(
        Concat(file, ":", e.mark.line + 1, ":", e.mark.column + 1, ": malformed YAML: ", e.msg));
  }
  const Reader r(file);
  ORBITANK_THROW_UNLESS(root.IsMap(), file,
                        ": the robot sidecar must be a YAML mapping with the keys base, joints, "
                        "tcp (and optionally name, ft_sensor, q_home)");
  Sidecar s;
  try {
    r.CheckKeys(root, "<top level>", {"name", "base", "joints", "tcp", "ft_sensor", "q_home"});
    if (root["name"]) s.name = r.String(root["name"], "name");
    ReadBase(r, r.Require(root, "<top level>", "base"), s);
    ReadJoints(r, r.Require(root, "<top level>", "joints"), s);
    s.tcp = r.Frame(r.Require(root, "<top level>", "tcp"), "tcp", "tcp");
    if (root["ft_sensor"]) s.ft_sensor = r.Frame(root["ft_sensor"], "ft_sensor", "ft_sensor");
    if (root["q_home"]) {
      const YAML::Node q = root["q_home"];
      ORBITANK_THROW_UNLESS(q.IsSequence(), r.At(q),
                            ": 'q_home' must be a list with one value per "
                            "joint of 'joints.names'");
      ORBITANK_THROW_UNLESS(q.size() == s.joint_names.size(), r.At(q), ": 'q_home' has ", q.size(),
                            " entries, but 'joints.names' lists ", s.joint_names.size(),
                            " joints (wrong vector size)");
      s.q_home = r.Numbers(q, "q_home", s.joint_names.size());
    }
  } catch (const YAML::Exception& e) {
    throw ConfigError(Concat(file, ":", e.mark.line + 1, ": invalid YAML content: ", e.msg));
  }
  return s;
}

}  // namespace orbitank::detail
