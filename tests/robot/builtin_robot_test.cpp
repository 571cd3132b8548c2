// The built-in CAESAR-like robot: sizes, values against models/caesar_like.{urdf,yaml} and
// docs/interpretation.md#robot, forward kinematics against the iiwa 14's standard DH parameters.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <random>
#include <sstream>

#include "orbitank/common/embedded_files.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "robot_test_util.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(BuiltinRobot, SizesAndNames) {
  const Robot robot = LoadBuiltinRobot();
  const Model& m = robot.model;
  EXPECT_EQ(m.base_type, BaseType::kFloating);
  EXPECT_EQ(m.nq, 14);
  EXPECT_EQ(m.nv, 13);
  EXPECT_EQ(m.njoints, 7);
  EXPECT_EQ(m.nbodies, 8);
  ASSERT_EQ(robot.drives.size(), 7u);
  for (int j = 0; j < 7; ++j) {
    EXPECT_EQ(m.joint_names[j], "iiwa_joint_" + std::to_string(j + 1));
    EXPECT_EQ(m.body_names[j + 1], "iiwa_link_" + std::to_string(j + 1));
    EXPECT_EQ(m.parent[j + 1], j);
    EXPECT_EQ(m.idx_q[j + 1], 7 + j);
    EXPECT_EQ(m.idx_v[j + 1], 6 + j);
    EXPECT_EQ(m.joint_type[j + 1], JointType::kRevolute);
    EXPECT_NEAR((m.axis[j + 1] - Vector3::UnitZ()).norm(), 0.0, 1e-15);
  }
  EXPECT_EQ(m.body_names[0], "satellite_bus");
  ASSERT_GE(m.tcp_frame, 0);
  EXPECT_EQ(m.frames[m.tcp_frame].name, "tcp");
  EXPECT_EQ(m.frames[m.tcp_frame].body, 7);
  ASSERT_GE(robot.ft_sensor_frame, 0);
  EXPECT_EQ(m.frames[robot.ft_sensor_frame].name, "ft_sensor");
  // Every URDF link is a frame; the massless flange is on link 7, 0.045 m up its z axis.
  const int flange = m.FrameIndex("iiwa_link_flange");
  ASSERT_GE(flange, 0);
  EXPECT_EQ(m.frames[flange].body, 7);
  EXPECT_NEAR((m.frames[flange].X_BF.translation() - Vector3(0, 0, 0.045)).norm(), 0.0, 1e-15);
  EXPECT_GE(m.FrameIndex("iiwa_link_0"), 0);
  EXPECT_NO_THROW(m.Validate());
}

TEST(BuiltinRobot, MassPropertiesMatchTheDocumentedValues) {
  const Model& m = LoadBuiltinRobot().model;
  // interpretation.md#robot: link 1..7 masses; the base = 800 kg bus + 5 kg mount (iiwa_link_0).
  const double link_mass[7] = {5.76, 6.35, 3.5, 3.5, 3.5, 1.8, 1.2};
  double total = 0.0;
  for (int i = 0; i < m.nbodies; ++i) total += m.inertia[i].mass;
  EXPECT_NEAR(total, 800.0 + 5.0 + 25.61, 1e-12);
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(m.inertia[j + 1].mass, link_mass[j], 1e-15);
  EXPECT_NEAR(m.inertia[1].com.y(), -0.03, 1e-15);
  EXPECT_NEAR(m.inertia[1].com.z(), 0.12, 1e-15);
  EXPECT_NEAR(m.inertia[1].inertia_com(0, 0), 0.033, 1e-15);
  EXPECT_NEAR(m.inertia[3].inertia_com(2, 2), 0.0076, 1e-15);
  // Base: bus (800 kg at 0, diag(350, 400, 300)) + mount (5 kg at (0.6 - 0.1, 0, 0.8 + 0.07)).
  const BodyInertia& b = m.inertia[0];
  EXPECT_NEAR(b.mass, 805.0, 1e-12);
  const Vector3 c_mount(0.5, 0.0, 0.87);
  const Vector3 com = 5.0 * c_mount / 805.0;
  EXPECT_NEAR((b.com - com).norm(), 0.0, 1e-14);
  // Parallel axis by hand about the combined COM.
  const Vector3 d_bus = -com, d_mount = c_mount - com;
  auto shift = [](double mass, const Vector3& d) {
    return Matrix3(mass * (d.squaredNorm() * Matrix3::Identity() - d * d.transpose()));
  };
  const Matrix3 expected = Vector3(350, 400, 300).asDiagonal().toDenseMatrix() + shift(800, d_bus) +
                           Vector3(0.05, 0.06, 0.03).asDiagonal().toDenseMatrix() +
                           shift(5.0, d_mount);
  EXPECT_NEAR((b.inertia_com - expected).cwiseAbs().maxCoeff(), 0.0, 1e-11);
}

TEST(BuiltinRobot, LimitsAndDrivesMatchTheDocumentedValues) {
  const Robot robot = LoadBuiltinRobot();
  const Model& m = robot.model;
  const double lim[7] = {2.96706, 2.09440, 2.96706, 2.09440, 2.96706, 2.09440, 3.05433};
  const double effort[7] = {320, 320, 176, 176, 110, 40, 40};
  const double vel[7] = {1.48353, 1.48353, 1.74533, 1.30900, 2.26893, 2.35619, 2.35619};
  const double K[7] = {3e4, 3e4, 2e4, 2e4, 1e4, 1e4, 1e4};
  const double B[7] = {2.0, 2.0, 1.0, 1.0, 0.4, 0.4, 0.4};
  const double tc[7] = {10, 10, 6, 6, 3, 3, 3};
  const double ts[7] = {12.5, 12.5, 7.5, 7.5, 3.75, 3.75, 3.75};
  const double dv[7] = {12, 12, 8, 8, 4, 4, 4};
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(m.q_upper[j], lim[j]);
    EXPECT_DOUBLE_EQ(m.q_lower[j], -lim[j]);
    EXPECT_DOUBLE_EQ(m.effort_limit[j], effort[j]);
    EXPECT_DOUBLE_EQ(m.velocity_limit[j], vel[j]);
    const JointDrive& d = robot.drives[j];
    EXPECT_DOUBLE_EQ(d.gear_ratio, 160.0);
    EXPECT_DOUBLE_EQ(d.stiffness, K[j]);
    EXPECT_DOUBLE_EQ(d.motor_inertia, B[j]);
    EXPECT_DOUBLE_EQ(d.friction.coulomb, tc[j]);
    EXPECT_DOUBLE_EQ(d.friction.stiction, ts[j]);
    EXPECT_DOUBLE_EQ(d.friction.viscous, dv[j]);
    EXPECT_DOUBLE_EQ(d.friction.stribeck_velocity, 0.02);
    EXPECT_EQ(d.friction.kind, FrictionParams::Kind::kStribeck);
    EXPECT_NEAR(d.soft_velocity_limit, 20.0 * kPi / 180.0, 1e-15);
  }
  EXPECT_EQ(robot.Stiffness().size(), 7);
  EXPECT_DOUBLE_EQ(robot.Stiffness()[2], 2e4);
  EXPECT_DOUBLE_EQ(robot.MotorInertia()[6], 0.4);
  EXPECT_DOUBLE_EQ(robot.JointDamping()[0], 0.0);
  const double home_deg[7] = {0, 30, 0, -60, 0, 60, 0};
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(robot.q_home[j], home_deg[j] * kPi / 180.0, 1e-15);
  const VectorX q = robot.HomeConfiguration();
  ASSERT_EQ(q.size(), 14);
  EXPECT_DOUBLE_EQ(q[6], 1.0);
  EXPECT_DOUBLE_EQ(q[8], robot.q_home[1]);
}

TEST(BuiltinRobot, FixedBaseVariant) {
  const Robot floating = LoadBuiltinRobot();
  const Robot fixed = LoadBuiltinRobot(BaseType::kFixed);
  const Model& m = fixed.model;
  EXPECT_EQ(m.base_type, BaseType::kFixed);
  EXPECT_EQ(m.nq, 7);
  EXPECT_EQ(m.nv, 7);
  EXPECT_NEAR((m.gravity - Vector3(0, 0, -9.81)).norm(), 0.0, 1e-15);
  EXPECT_NEAR((floating.model.gravity).norm(), 0.0, 0.0);
  for (int i = 1; i < m.nbodies; ++i) {
    EXPECT_EQ(m.idx_q[i], i - 1);
    EXPECT_EQ(m.idx_v[i], i - 1);
    EXPECT_TRUE(m.X_PJ[i].isApprox(floating.model.X_PJ[i], 1e-15));
  }
  EXPECT_NO_THROW(m.Validate());
}

// The example sidecar printed in docs/robot_files.md loads and equals the shipped one.
TEST(BuiltinRobot, DocumentedExampleLoads) {
  std::ifstream in(std::string(ORBITANK_SOURCE_DIR) + "/docs/robot_files.md");
  ASSERT_TRUE(in.good());
  std::stringstream doc;
  doc << in.rdbuf();
  const std::string text = doc.str();
  const std::size_t begin = text.find("```yaml\n");
  ASSERT_NE(begin, std::string::npos);
  const std::size_t end = text.find("```", begin + 8);
  const std::string yaml = text.substr(begin + 8, end - begin - 8);
  const Robot doc_robot = LoadRobotFromStrings(*EmbeddedFile("models/caesar_like.urdf"), yaml,
                                               "caesar_like.urdf", "docs/robot_files.md");
  const Robot robot = LoadBuiltinRobot();
  EXPECT_TRUE(doc_robot.Stiffness() == robot.Stiffness());
  EXPECT_TRUE(doc_robot.MotorInertia() == robot.MotorInertia());
  EXPECT_TRUE(doc_robot.q_home == robot.q_home);
  for (int j = 0; j < 7; ++j) {
    EXPECT_DOUBLE_EQ(doc_robot.drives[j].friction.stiction, robot.drives[j].friction.stiction);
  }
  EXPECT_NEAR(doc_robot.model.inertia[0].mass, robot.model.inertia[0].mass, 0.0);
}

// Standard DH with a_i = 0 (interpretation.md#robot): T_i = Rz(theta_i) Tz(d_i) Rx(alpha_i), from
// iiwa_link_0 to the flange. Compared with the model's kinematics (independent chain product over
// X_PJ, axis).
TEST(BuiltinRobot, ForwardKinematicsMatchesDh) {
  const Robot robot = LoadBuiltinRobot();
  const Model& m = robot.model;
  const double d[7] = {0.360, 0, 0.420, 0, 0.400, 0, 0.126};
  const double alpha[7] = {-kPi / 2, kPi / 2, kPi / 2, -kPi / 2, -kPi / 2, kPi / 2, 0};
  const Isometry3 X_base_link0 = m.frames[m.FrameIndex("iiwa_link_0")].X_BF;
  EXPECT_NEAR((X_base_link0.translation() - Vector3(0.6, 0, 0.8)).norm(), 0.0, 1e-15);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    VectorX qj(7);
    for (int j = 0; j < 7; ++j) qj[j] = u(rng) * m.q_upper[j];
    Isometry3 dh = Isometry3::Identity();
    for (int j = 0; j < 7; ++j) {
      dh = dh * Eigen::AngleAxisd(qj[j], Vector3::UnitZ()) * Eigen::Translation3d(0, 0, d[j]) *
           Eigen::AngleAxisd(alpha[j], Vector3::UnitX());
    }
    const Isometry3 X_base_tcp = testing_util::FramePoseInBase(m, qj, m.tcp_frame);
    const Isometry3 urdf = X_base_link0.inverse() * X_base_tcp;
    EXPECT_NEAR((urdf.translation() - dh.translation()).norm(), 0.0, 1e-12) << "trial " << trial;
    EXPECT_NEAR((urdf.linear() - dh.linear()).norm(), 0.0, 1e-12) << "trial " << trial;
  }
}

// The dynamics module's ForwardKinematics on the loaded model agrees with the chain product above
// (floating base at a random pose: X_WF = X_WB X_BF) for every frame.
TEST(BuiltinRobot, DynamicsForwardKinematicsAgrees) {
  const Robot robot = LoadBuiltinRobot();
  const Model& m = robot.model;
  Data data(m);
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (int trial = 0; trial < 10; ++trial) {
    VectorX q = m.Neutral();
    const Vector3 p(u(rng), u(rng), u(rng));
    const Quaternion quat = Quaternion(u(rng), u(rng), u(rng), u(rng)).normalized();
    q.head<3>() = p;
    q.segment<4>(3) = quat.coeffs();  // x y z w
    for (int j = 0; j < 7; ++j) q[7 + j] = u(rng) * m.q_upper[j];
    ForwardKinematics(m, data, q);
    Isometry3 X_WB = Isometry3::Identity();
    X_WB.linear() = quat.toRotationMatrix();
    X_WB.translation() = p;
    const VectorX qj = q.tail(7);
    for (int f = 0; f < static_cast<int>(m.frames.size()); ++f) {
      const Isometry3 expected = X_WB * testing_util::FramePoseInBase(m, qj, f);
      EXPECT_TRUE(data.X_WF[f].isApprox(expected, 1e-12)) << m.frames[f].name;
    }
  }
}

}  // namespace
}  // namespace orbitank
