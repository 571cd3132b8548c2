// The rigid-body layer: a URDF alone gives a Model (fixed or floating root, the root's own
// inertia as the base); the sidecar only adds drives, TCP, sensors and an optional bus, and the
// plant and the controllers refuse a robot without drives.
#include <gtest/gtest.h>

#include <functional>
#include <random>
#include <string>
#include <vector>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "orbitank/robot/urdf_model.hpp"

namespace orbitank {
namespace {

// Root "hub" (2 kg, COM 0.1 m up) carries a revolute and then a prismatic joint; "tool" is fixed.
const std::string kUrdf = R"(<?xml version="1.0"?>
<robot name="hub_arm">
  <link name="hub">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
  </link>
  <joint name="shoulder" type="revolute">
    <parent link="hub"/>
    <child link="upper"/>
    <origin xyz="0.1 0 0.2" rpy="0 0.3 0"/>
    <axis xyz="0 1 0"/>
    <limit lower="-2" upper="2" effort="80" velocity="1.0"/>
  </joint>
  <link name="upper">
    <inertial>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.05" iyz="0" izz="0.004"/>
    </inertial>
  </link>
  <joint name="slide" type="prismatic">
    <parent link="upper"/>
    <child link="fore"/>
    <origin xyz="0 0 0.5" rpy="0.4 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="0" upper="0.3" effort="200" velocity="0.2"/>
  </joint>
  <link name="fore">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="1.0"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <joint name="tool_mount" type="fixed">
    <parent link="fore"/>
    <child link="tool"/>
    <origin xyz="0 0 0.2" rpy="0 0 0"/>
  </joint>
  <link name="tool"/>
</robot>
)";

// Drives and a TCP only: no bus mass, identity mount, so the bus adds nothing.
const std::string kSidecarNoBus = R"(base:
  type: floating
joints:
  names: [shoulder, slide]
  stiffness: [1.0e4, 2.0e5]
  motor_inertia: [0.5, 2.0]
  soft_velocity_limit: 0.1
tcp: {link: tool}
)";

std::string Replace(std::string s, const std::string& from, const std::string& to) {
  const auto pos = s.find(from);
  EXPECT_NE(pos, std::string::npos) << from;
  if (pos != std::string::npos) s.replace(pos, from.size(), to);
  return s;
}

void ExpectMessage(const std::function<void()>& f, const std::vector<std::string>& parts) {
  try {
    f();
    ADD_FAILURE() << "no ConfigError";
  } catch (const ConfigError& e) {
    for (const std::string& p : parts) EXPECT_NE(std::string(e.what()).find(p), std::string::npos)
        << "'" << p << "' not in: " << e.what();
  }
}

VectorX RandomJoints(const Model& m, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  VectorX qj(m.njoints);
  for (int j = 0; j < m.njoints; ++j) qj[j] = m.q_lower[j] + u(rng) * (m.q_upper[j] - m.q_lower[j]);
  return qj;
}

VectorX RandomConfiguration(const Model& m, std::mt19937& rng) {
  VectorX q = m.Neutral();
  if (m.floating()) {
    std::normal_distribution<double> n(0.0, 1.0);
    q.head<3>() = Vector3(n(rng), n(rng), n(rng));
    q.segment<4>(3) = Eigen::Vector4d(n(rng), n(rng), n(rng), n(rng)).normalized();
  }
  q.tail(m.njoints) = RandomJoints(m, rng);
  return q;
}

MatrixX MassMatrix(const Model& m, const VectorX& q) {
  Data data(m);
  MatrixX M = Crba(m, data, q);
  return M.selfadjointView<Eigen::Lower>();
}

TEST(UrdfModel, FixedRootWithoutSidecar) {
  const Model m = LoadUrdfModelFromString(kUrdf, BaseType::kFixed, "hub_arm.urdf");
  EXPECT_EQ(m.name, "hub_arm");
  EXPECT_EQ(m.base_type, BaseType::kFixed);
  EXPECT_EQ(m.nq, 2);
  EXPECT_EQ(m.nv, 2);
  EXPECT_EQ(m.body_names[0], "hub");
  EXPECT_EQ(m.joint_type[2], JointType::kPrismatic);
  EXPECT_EQ(m.tcp_frame, -1);  // a TCP is the sidecar's
  EXPECT_NEAR(m.gravity.norm(), 0.0, 0.0);
  EXPECT_TRUE(m.X_W_base.matrix().isIdentity(0.0));
  for (const char* link : {"hub", "upper", "fore", "tool"}) EXPECT_GE(m.FrameIndex(link), 0);
  const Frame& tool = m.frames[m.FrameIndex("tool")];
  EXPECT_EQ(tool.body, 2);
  EXPECT_NEAR((tool.X_BF.translation() - Vector3(0, 0, 0.2)).norm(), 0.0, 1e-15);
  EXPECT_NO_THROW(m.Validate());
}

TEST(UrdfModel, FloatingRootHasTheUrdfsOwnInertia) {
  const Model m = LoadUrdfModelFromString(kUrdf, BaseType::kFloating, "hub_arm.urdf");
  EXPECT_EQ(m.nq, 9);
  EXPECT_EQ(m.nv, 8);
  EXPECT_EQ(m.idx_q[1], 7);
  EXPECT_EQ(m.idx_v[2], 7);
  const BodyInertia& b = m.inertia[0];
  EXPECT_DOUBLE_EQ(b.mass, 2.0);
  EXPECT_NEAR((b.com - Vector3(0, 0, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((b.inertia_com - Vector3(0.02, 0.03, 0.04).asDiagonal().toDenseMatrix()).norm(),
              0.0, 1e-15);
  // The base block of M is the whole system's spatial inertia in base axes: its linear part is
  // the total URDF mass (2 + 3 + 1 kg) times the identity, nothing more.
  std::mt19937 rng(7);
  const MatrixX M = MassMatrix(m, RandomConfiguration(m, rng));
  EXPECT_NEAR((M.topLeftCorner<3, 3>() - 6.0 * Matrix3::Identity()).norm(), 0.0, 1e-12);
}

TEST(UrdfModel, FloatingRootWithoutMassIsAClearError) {
  const std::string massless = Replace(kUrdf, R"(<link name="hub">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="2.0"/>
      <inertia ixx="0.02" ixy="0" ixz="0" iyy="0.03" iyz="0" izz="0.04"/>
    </inertial>
  </link>)", R"(<link name="hub"/>)");
  EXPECT_NO_THROW(LoadUrdfModelFromString(massless, BaseType::kFixed, "hub_arm.urdf"));
  ExpectMessage([&] { LoadUrdfModelFromString(massless, BaseType::kFloating, "hub_arm.urdf"); },
                {"hub_arm.urdf", "floating base has no mass", "'hub'"});
  // With a sidecar that gives no bus either, the message points at 'base.mass' too.
  ExpectMessage([&] { LoadRobotFromStrings(massless, kSidecarNoBus, "hub_arm.urdf", "s.yaml"); },
                {"floating base has no mass", "s.yaml", "'base.mass'"});
}

TEST(UrdfModel, MissingFileNamesThePath) {
  ExpectMessage([] { LoadUrdfModel("/nonexistent/arm.urdf"); },
                {"/nonexistent/arm.urdf", "cannot open the URDF file"});
}

TEST(UrdfModel, MassMatrixEqualsTheFullLoadWithoutBus) {
  const Model plain = LoadUrdfModelFromString(kUrdf, BaseType::kFloating, "hub_arm.urdf");
  const Robot full = LoadRobotFromStrings(kUrdf, kSidecarNoBus, "hub_arm.urdf", "s.yaml");
  EXPECT_NEAR(full.model.inertia[0].mass, 2.0, 0.0);  // only the root link: no bus
  ASSERT_EQ(full.model.nv, plain.nv);
  std::mt19937 rng(11);
  for (int k = 0; k < 5; ++k) {
    const VectorX q = RandomConfiguration(plain, rng);
    EXPECT_NEAR((MassMatrix(plain, q) - MassMatrix(full.model, q)).norm(), 0.0, 1e-12);
  }
}

TEST(UrdfModel, SidecarBusIsOptional) {
  const std::string with_bus = Replace(kSidecarNoBus, "  type: floating\n",
                                       "  type: floating\n  mass: 50.0\n  inertia: [4, 5, 6]\n");
  const Robot r = LoadRobotFromStrings(kUrdf, with_bus, "hub_arm.urdf", "s.yaml");
  EXPECT_DOUBLE_EQ(r.model.inertia[0].mass, 52.0);  // bus + root link
  ExpectMessage([&] { LoadRobotFromStrings(kUrdf, Replace(with_bus, "  mass: 50.0\n", ""),
                                           "hub_arm.urdf", "s.yaml"); },
                {"s.yaml", "'base.inertia' is given without 'base.mass'"});
  ExpectMessage([&] { LoadRobotFromStrings(kUrdf, Replace(with_bus, "  inertia: [4, 5, 6]\n", ""),
                                           "hub_arm.urdf", "s.yaml"); },
                {"s.yaml", "'base' is missing the required key 'inertia'"});
}

TEST(UrdfModel, BuiltinArmFromItsUrdfAlone) {
  const auto urdf = EmbeddedFile("models/caesar_like.urdf");
  ASSERT_TRUE(urdf.has_value());
  const Model fixed = LoadUrdfModelFromString(*urdf, BaseType::kFixed, "caesar_like.urdf");
  const Model floating = LoadUrdfModelFromString(*urdf, BaseType::kFloating, "caesar_like.urdf");
  EXPECT_EQ(floating.body_names[0], "iiwa_link_0");
  EXPECT_DOUBLE_EQ(floating.inertia[0].mass, 5.0);  // the mount link, no 800 kg bus
  const Model builtin_fixed = LoadBuiltinRobot(BaseType::kFixed).model;
  const Model builtin_floating = LoadBuiltinRobot(BaseType::kFloating).model;
  // The bus and the mount pose change only the base: the fixed-base M and the joint block of the
  // floating M are the same as the full load's.
  std::mt19937 rng(3);
  for (int k = 0; k < 5; ++k) {
    const VectorX qj = RandomJoints(fixed, rng);
    const MatrixX M = MassMatrix(fixed, qj);
    EXPECT_NEAR((M - MassMatrix(builtin_fixed, qj)).norm(), 0.0, 1e-12 * M.norm());
    VectorX q = builtin_floating.Neutral();
    q.tail(7) = qj;
    EXPECT_NEAR((M - MassMatrix(builtin_floating, q).bottomRightCorner(7, 7)).norm(), 0.0,
                1e-12 * M.norm());
    EXPECT_NEAR((M - MassMatrix(floating, q).bottomRightCorner(7, 7)).norm(), 0.0,
                1e-12 * M.norm());
  }
}

TEST(UrdfModel, PlantAndControllerNeedTheSidecar) {
  Robot rigid;
  rigid.model = LoadUrdfModelFromString(kUrdf, BaseType::kFloating, "hub_arm.urdf");
  ExpectMessage([&] { RequireDrives(rigid, "plant"); },
                {"plant", "'hub_arm'", "no drives", "sidecar"});
  ExpectMessage([&] { Plant plant(rigid, PlantOptions{}); }, {"plant", "drives"});
  ExpectMessage([&] { ControlCascade cascade(rigid); }, {"control cascade", "drives"});
  // The same URDF with its sidecar passes the check.
  const Robot full = LoadRobotFromStrings(kUrdf, kSidecarNoBus, "hub_arm.urdf", "s.yaml");
  EXPECT_NO_THROW(RequireDrives(full, "plant"));
  Robot bad = full;
  bad.drives[1].motor_inertia = 0.0;
  ExpectMessage([&] { RequireDrives(bad, "plant"); }, {"plant", "drive 1", "(slide)",
                                                       "motor_inertia must be > 0"});
}

}  // namespace
}  // namespace orbitank
