// Bad robot files: each must give a ConfigError whose message names the file, the element and
// the problem. Nothing may crash or pass silently.
#include <gtest/gtest.h>

#include <functional>
#include <string>
#include <vector>

#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

const char* kUrdfName = "two_link.urdf";
const char* kYamlName = "two_link.yaml";

const std::string kUrdf = R"(<?xml version="1.0"?>
<robot name="two_link">
  <link name="mount">
    <inertial>
      <origin xyz="0 0 0.05" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/>
    </inertial>
  </link>
  <joint name="j1" type="revolute">
    <parent link="mount"/>
    <child link="l1"/>
    <origin xyz="0 0 0.1" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="100" velocity="1.5"/>
  </joint>
  <link name="l1">
    <inertial>
      <origin xyz="0 0 0.2" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.005"/>
    </inertial>
  </link>
  <joint name="j2" type="revolute">
    <parent link="l1"/>
    <child link="l2"/>
    <origin xyz="0 0 0.4" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2" upper="2" effort="50" velocity="1.5"/>
  </joint>
  <link name="l2">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
    </inertial>
  </link>
  <joint name="j_tool" type="fixed">
    <parent link="l2"/>
    <child link="tool"/>
    <origin xyz="0 0 0.3" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
)";

const std::string kYaml = R"(name: two_link
base:
  type: floating
  mass: 100.0
  com: [0, 0, 0]
  inertia: [10, 12, 14]
  mount: {xyz: [0.5, 0, 0.5], rpy: [0, 0, 0]}
joints:
  names: [j1, j2]
  gear_ratio: 100
  stiffness: [1.0e4, 5.0e3]
  motor_inertia: [0.5, 0.2]
  soft_velocity_limit: 0.5
  friction:
    kind: stribeck
    coulomb: [2.0, 1.0]
    stiction: [2.5, 1.2]
    viscous: 1.0
tcp:
  name: tcp
  link: tool
  xyz: [0, 0, 0.02]
ft_sensor:
  link: tool
q_home: [0.1, 0.5]
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const std::size_t pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << "test setup: '" << from << "' not found";
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

// Expects a ConfigError whose message contains every one of `parts`.
void ExpectError(const std::function<void()>& load, const std::vector<std::string>& parts) {
  try {
    load();
    ADD_FAILURE() << "no ConfigError thrown; expected a message with '" << parts.front() << "'";
  } catch (const ConfigError& e) {
    const std::string msg = e.what();
    for (const std::string& p : parts) {
      EXPECT_NE(msg.find(p), std::string::npos) << "message lacks '" << p << "': " << msg;
    }
  } catch (const std::exception& e) {
    ADD_FAILURE() << "wrong exception type: " << e.what();
  }
}

void ExpectUrdfError(const std::string& urdf, const std::vector<std::string>& parts) {
  std::vector<std::string> all{kUrdfName};
  all.insert(all.end(), parts.begin(), parts.end());
  ExpectError([&] { LoadRobotFromStrings(urdf, kYaml, kUrdfName, kYamlName); }, all);
}

void ExpectYamlError(const std::string& yaml, const std::vector<std::string>& parts) {
  std::vector<std::string> all{kYamlName};
  all.insert(all.end(), parts.begin(), parts.end());
  ExpectError([&] { LoadRobotFromStrings(kUrdf, yaml, kUrdfName, kYamlName); }, all);
}

TEST(RobotFiles, GoodFilesLoad) {
  const Robot r = LoadRobotFromStrings(kUrdf, kYaml, kUrdfName, kYamlName);
  EXPECT_EQ(r.model.nq, 9);
  EXPECT_EQ(r.model.nv, 8);
  EXPECT_EQ(r.name, "two_link");
  EXPECT_DOUBLE_EQ(r.drives[1].stiffness, 5e3);
  EXPECT_DOUBLE_EQ(r.drives[1].friction.viscous, 1.0);
  EXPECT_DOUBLE_EQ(r.drives[0].gear_ratio, 100.0);
  EXPECT_EQ(r.model.frames[r.ft_sensor_frame].name, "ft_sensor");
  EXPECT_NEAR((r.model.frames[r.model.tcp_frame].X_BF.translation() - Vector3(0, 0, 0.32)).norm(),
              0.0, 1e-15);
}

TEST(RobotFiles, FixedBaseFromYaml) {
  std::string yaml = Replace(kYaml, "  type: floating\n  mass: 100.0\n  com: [0, 0, 0]\n  inertia: [10, 12, 14]\n",
                             "  type: fixed\n  gravity: [0, 0, -9.81]\n"
                             "  world_pose: {xyz: [1, 2, 3], rpy: [0, 0, 0.5]}\n");
  const Robot r = LoadRobotFromStrings(kUrdf, yaml, kUrdfName, kYamlName);
  const Model& m = r.model;
  EXPECT_EQ(m.base_type, BaseType::kFixed);
  EXPECT_EQ(m.nq, 2);
  EXPECT_EQ(m.nv, 2);
  EXPECT_EQ(m.idx_q[1], 0);
  EXPECT_EQ(m.idx_v[2], 1);
  EXPECT_NEAR((m.gravity - Vector3(0, 0, -9.81)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((m.X_W_base.translation() - Vector3(1, 2, 3)).norm(), 0.0, 1e-15);
  EXPECT_NEAR(m.inertia[0].mass, 2.0, 1e-15);  // only the URDF root link
  EXPECT_EQ(r.HomeConfiguration().size(), 2);
}

TEST(RobotFiles, PerJointFrictionKinds) {
  std::string yaml = Replace(kYaml, "kind: stribeck", "kind: [lugre, stribeck]\n    lugre_sigma0: [2.0e5, 1.0e5]");
  const Robot r = LoadRobotFromStrings(kUrdf, yaml, kUrdfName, kYamlName);
  EXPECT_EQ(r.drives[0].friction.kind, FrictionParams::Kind::kLuGre);
  EXPECT_EQ(r.drives[1].friction.kind, FrictionParams::Kind::kStribeck);
  EXPECT_DOUBLE_EQ(r.drives[0].friction.lugre_sigma0, 2.0e5);
  ExpectYamlError(Replace(kYaml, "kind: stribeck", "kind: [lugre]"),
                  {"joints.friction.kind", "wrong vector size"});
}

// --- URDF ---------------------------------------------------------------------------------------

TEST(RobotFiles, MissingInertiaElement) {
  ExpectUrdfError(Replace(kUrdf, R"(<inertia ixx="0.03" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.005"/>)", ""),
                  {"link 'l1'", "no <inertia>"});
}

TEST(RobotFiles, MovingLinkWithoutInertial) {
  std::string urdf = Replace(kUrdf, R"(<link name="l2">
    <inertial>
      <origin xyz="0 0 0.15" rpy="0 0 0"/>
      <mass value="1.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.002"/>
    </inertial>
  </link>)", R"(<link name="l2"/>)");
  ExpectUrdfError(urdf, {"link 'l2'", "joint 'j2'", "no mass"});
}

TEST(RobotFiles, NonPositiveDefiniteInertia) {
  ExpectUrdfError(Replace(kUrdf, R"(ixx="0.03" ixy="0")", R"(ixx="-0.03" ixy="0")"),
                  {"link 'l1'", "<inertia>", "not positive definite"});
  // Positive but impossible: Izz > Ixx + Iyy.
  ExpectUrdfError(Replace(kUrdf, R"(iyy="0.03" iyz="0" izz="0.005")", R"(iyy="0.03" iyz="0" izz="0.07")"),
                  {"link 'l1'", "triangle inequality"});
  // Off-diagonal making it indefinite.
  ExpectUrdfError(Replace(kUrdf, R"(ixx="0.03" ixy="0")", R"(ixx="0.03" ixy="0.05")"),
                  {"link 'l1'", "not positive definite"});
}

TEST(RobotFiles, NonPositiveMass) {
  ExpectUrdfError(Replace(kUrdf, R"(<mass value="3.0"/>)", R"(<mass value="0"/>)"),
                  {"link 'l1'", "<mass", "must be > 0"});
  ExpectUrdfError(Replace(kUrdf, R"(<mass value="3.0"/>)", R"(<mass value="-1"/>)"),
                  {"link 'l1'", "<mass", "must be > 0"});
}

TEST(RobotFiles, UnknownJointType) {
  ExpectUrdfError(Replace(kUrdf, R"(<joint name="j2" type="revolute">)", R"(<joint name="j2" type="screw">)"),
                  {":24", "joint 'j2'", "unknown joint type 'screw'"});
}

TEST(RobotFiles, FloatingOrPlanarJointInsideTree) {
  ExpectUrdfError(Replace(kUrdf, R"(<joint name="j2" type="revolute">)", R"(<joint name="j2" type="floating">)"),
                  {"joint 'j2'", "'floating'", "not supported inside the tree"});
  ExpectUrdfError(Replace(kUrdf, R"(<joint name="j1" type="revolute">)", R"(<joint name="j1" type="planar">)"),
                  {"joint 'j1'", "'planar'", "not supported inside the tree"});
}

TEST(RobotFiles, RevoluteWithoutLimit) {
  ExpectUrdfError(Replace(kUrdf, R"(<limit lower="-2" upper="2" effort="50" velocity="1.5"/>)", ""),
                  {"joint 'j2'", "no <limit>"});
}

TEST(RobotFiles, LinkWithTwoParents) {
  // j2 now also ends in l1, which already hangs on j1.
  std::string urdf = Replace(kUrdf, R"(<parent link="l1"/>
    <child link="l2"/>)", R"(<parent link="mount"/>
    <child link="l1"/>)");
  ExpectUrdfError(urdf, {"link 'l1'", "two parent joints", "'j1'", "'j2'", "not a tree"});
}

TEST(RobotFiles, CycleIsNotATree) {
  // mount -> l1 -> l2 -> tool, plus tool -> mount: every link has a parent.
  std::string urdf = Replace(kUrdf, "</robot>", R"(<joint name="j_back" type="fixed">
    <parent link="tool"/>
    <child link="mount"/>
  </joint>
</robot>)");
  ExpectUrdfError(urdf, {"no root link", "cycle", "not a tree"});
  // A cycle hanging off a valid root: l1 -> l2 -> l3 -> l2 is impossible without two parents,
  // so a detached cycle: extra links a <-> b with a root elsewhere.
  urdf = Replace(kUrdf, "</robot>", R"(<link name="a"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <link name="b"><inertial><mass value="1"/><inertia ixx="1" ixy="0" ixz="0" iyy="1" iyz="0" izz="1"/></inertial></link>
  <joint name="ab" type="revolute"><parent link="a"/><child link="b"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
  <joint name="ba" type="revolute"><parent link="b"/><child link="a"/><limit lower="-1" upper="1" effort="1" velocity="1"/></joint>
</robot>)");
  ExpectUrdfError(urdf, {"cycle", "not reachable from the root link 'mount'", "not a tree"});
}

TEST(RobotFiles, TwoRoots) {
  std::string urdf = Replace(kUrdf, "</robot>", R"(<link name="orphan"/>
</robot>)");
  ExpectUrdfError(urdf, {"2 root links", "'mount'", "'orphan'", "single root"});
}

TEST(RobotFiles, UndefinedLinkInJoint) {
  ExpectUrdfError(Replace(kUrdf, R"(<child link="l2"/>)", R"(<child link="l9"/>)"),
                  {"joint 'j2'", "child link 'l9' is not defined"});
}

TEST(RobotFiles, MalformedXml) {
  ExpectUrdfError(Replace(kUrdf, "</joint>\n  <link name=\"l2\">", "\n  <link name=\"l2\">"),
                  {"malformed XML"});
  ExpectUrdfError("this is not xml at all <", {"malformed XML"});
  ExpectUrdfError("", {"malformed XML"});
  ExpectUrdfError("<?xml version=\"1.0\"?>\n<model name=\"x\"/>", {"root element is <model>", "<robot>"});
}

TEST(RobotFiles, UrdfdomErrorsAreReported) {
  // Numbers that are not numbers are caught with their element and line.
  ExpectUrdfError(Replace(kUrdf, R"(<mass value="3.0"/>)", R"(<mass value="heavy"/>)"),
                  {":20", "link 'l1'", "<mass>", "'value'", "'heavy'"});
  ExpectUrdfError(Replace(kUrdf, R"(<origin xyz="0 0 0.4" rpy)", R"(<origin xyz="0 0.4" rpy)"),
                  {"joint 'j2'", "<origin>", "'xyz'", "3 numbers"});
  ExpectUrdfError(Replace(kUrdf, R"(effort="50")", R"(effort="-50")"),
                  {"joint 'j2'", "effort", "must both be > 0"});
  // Something only urdfdom checks: its own message ends up in the exception.
  ExpectUrdfError(Replace(kUrdf, R"(<robot name="two_link">)", R"(<robot name="two_link" version="3.1">)"),
                  {"urdfdom"});
}

TEST(RobotFiles, MissingFiles) {
  ExpectError([] { LoadRobot("/nonexistent/robot.urdf", "/nonexistent/robot.yaml"); },
              {"/nonexistent/robot.urdf", "cannot open", "URDF"});
  const std::string urdf = std::string(ORBITANK_SOURCE_DIR) + "/models/caesar_like.urdf";
  ExpectError([&] { LoadRobot(urdf, "/nonexistent/robot.yaml"); },
              {"/nonexistent/robot.yaml", "cannot open", "YAML"});
}

// --- YAML ---------------------------------------------------------------------------------------

TEST(RobotFiles, NegativeStiffness) {
  ExpectYamlError(Replace(kYaml, "stiffness: [1.0e4, 5.0e3]", "stiffness: [1.0e4, -5.0e3]"),
                  {":11", "joints.stiffness[1]", "joint 'j2'", "stiffness"});
  ExpectYamlError(Replace(kYaml, "stiffness: [1.0e4, 5.0e3]", "stiffness: 0"),
                  {"joints.stiffness", "must be > 0"});
}

TEST(RobotFiles, NonPositiveMotorInertia) {
  ExpectYamlError(Replace(kYaml, "motor_inertia: [0.5, 0.2]", "motor_inertia: [0.0, 0.2]"),
                  {"joints.motor_inertia[0]", "joint 'j1'", "motor inertia B must be > 0"});
  ExpectYamlError(Replace(kYaml, "motor_inertia: [0.5, 0.2]", "motor_inertia: [0.5, -0.2]"),
                  {"joints.motor_inertia[1]", "joint 'j2'", "motor inertia B must be > 0"});
}

TEST(RobotFiles, UnknownKeys) {
  ExpectYamlError(kYaml + "colour: red\n", {":26", "unknown key 'colour'", "<top level>"});
  ExpectYamlError(Replace(kYaml, "  mass: 100.0", "  mass: 100.0\n  masss: 1.0"),
                  {"unknown key 'masss'", "'base'"});
  ExpectYamlError(Replace(kYaml, "    viscous: 1.0", "    viscous: 1.0\n    coulomb_friction: 1"),
                  {"unknown key 'coulomb_friction'", "'joints.friction'"});
  ExpectYamlError(Replace(kYaml, "mount: {xyz: [0.5, 0, 0.5], rpy: [0, 0, 0]}",
                          "mount: {xyz: [0.5, 0, 0.5], quat: [0, 0, 0, 1]}"),
                  {"unknown key 'quat'", "'base.mount'"});
  ExpectYamlError(Replace(kYaml, "  xyz: [0, 0, 0.02]", "  xyz: [0, 0, 0.02]\n  offset: 1"),
                  {"unknown key 'offset'", "'tcp'"});
}

TEST(RobotFiles, DuplicateKeys) {
  ExpectYamlError(Replace(kYaml, "  gear_ratio: 100", "  gear_ratio: 100\n  gear_ratio: 50"),
                  {":11", "key 'gear_ratio' appears twice", "'joints'"});
}

TEST(RobotFiles, WrongVectorSizes) {
  ExpectYamlError(Replace(kYaml, "stiffness: [1.0e4, 5.0e3]", "stiffness: [1.0e4, 5.0e3, 1.0]"),
                  {"joints.stiffness", "3 entries", "2 joints", "wrong vector size"});
  ExpectYamlError(Replace(kYaml, "coulomb: [2.0, 1.0]", "coulomb: [2.0]"),
                  {"joints.friction.coulomb", "1 entries", "wrong vector size"});
  ExpectYamlError(Replace(kYaml, "q_home: [0.1, 0.5]", "q_home: [0.1, 0.5, 0.0]"),
                  {"q_home", "3 entries", "wrong vector size"});
  ExpectYamlError(Replace(kYaml, "com: [0, 0, 0]", "com: [0, 0]"),
                  {"base.com", "2 entries", "expected 3"});
  ExpectYamlError(Replace(kYaml, "inertia: [10, 12, 14]", "inertia: [10, 12]"),
                  {"base.inertia"});
  ExpectYamlError(Replace(kYaml, "inertia: [10, 12, 14]", "inertia: [[10, 0, 0], [0, 12, 0]]"),
                  {"base.inertia"});
}

TEST(RobotFiles, BaseInertiaChecked) {
  ExpectYamlError(Replace(kYaml, "inertia: [10, 12, 14]", "inertia: [10, 12, 40]"),
                  {"base.inertia", "triangle inequality"});
  ExpectYamlError(Replace(kYaml, "inertia: [10, 12, 14]",
                          "inertia: [[10, 20, 0], [20, 12, 0], [0, 0, 14]]"),
                  {"base.inertia", "not positive definite"});
  ExpectYamlError(Replace(kYaml, "mass: 100.0", "mass: -100.0"), {"base.mass", "must be > 0"});
  ExpectYamlError(Replace(kYaml, "type: floating", "type: flying"),
                  {"base.type", "'flying'", "floating or fixed"});
}

TEST(RobotFiles, MalformedYaml) {
  ExpectYamlError(Replace(kYaml, "names: [j1, j2]", "names: [j1, j2"), {"malformed YAML"});
  ExpectYamlError("- just\n- a list\n", {"mapping"});
  ExpectYamlError(Replace(kYaml, "mass: 100.0", "mass: heavy"), {"base.mass", "not a number"});
}

TEST(RobotFiles, TcpOnMissingLink) {
  ExpectYamlError(Replace(kYaml, "  link: tool\n  xyz", "  link: gripper\n  xyz"),
                  {"tcp.link", "'gripper'", "not a link of", kUrdfName});
}

TEST(RobotFiles, StictionBelowCoulomb) {
  ExpectYamlError(Replace(kYaml, "stiction: [2.5, 1.2]", "stiction: [2.5, 0.8]"),
                  {"joints.friction.stiction[1]", "joint 'j2'", ">= the Coulomb"});
}

TEST(RobotFiles, JointListMustMatchUrdf) {
  ExpectYamlError(Replace(kYaml, "names: [j1, j2]", "names: [j1, j3]"),
                  {"joints.names", "'j2'"});
  ExpectYamlError(Replace(kYaml, "names: [j1, j2]", "names: [j1, j1]"), {"joints.names", "twice"});
}

TEST(RobotFiles, JointListOrderIsRespected) {
  // Lists in the order of joints.names, which need not be the model order.
  std::string yaml = Replace(kYaml, "names: [j1, j2]", "names: [j2, j1]");
  const Robot r = LoadRobotFromStrings(kUrdf, yaml, kUrdfName, kYamlName);
  EXPECT_EQ(r.model.joint_names[0], "j1");
  EXPECT_DOUBLE_EQ(r.drives[0].stiffness, 5e3);
  EXPECT_DOUBLE_EQ(r.drives[1].stiffness, 1e4);
  EXPECT_DOUBLE_EQ(r.q_home[0], 0.5);
}

TEST(RobotFiles, OtherRangeChecks) {
  ExpectYamlError(Replace(kYaml, "q_home: [0.1, 0.5]", "q_home: [0.1, 2.5]"),
                  {"q_home", "joint 'j2'", "outside the URDF limits"});
  ExpectYamlError(Replace(kYaml, "soft_velocity_limit: 0.5", "soft_velocity_limit: 2.0"),
                  {"soft_velocity_limit", "above the URDF velocity limit"});
  ExpectYamlError(Replace(kYaml, "kind: stribeck", "kind: coulomb"),
                  {"joints.friction.kind", "'coulomb'", "stribeck or lugre"});
  ExpectYamlError(Replace(kYaml, "mount: {xyz", "world_pose: {xyz: [1, 0, 0]}\n  mount: {xyz"),
                  {"base.world_pose", "type: fixed"});
  ExpectYamlError(Replace(kYaml, "  stiffness: [1.0e4, 5.0e3]\n", ""),
                  {"'joints'", "required key 'stiffness'"});
  ExpectYamlError(Replace(kYaml, "  name: tcp\n", "  name: l1\n"), {"tcp.name", "'l1'", "already exists"});
}

}  // namespace
}  // namespace orbitank
