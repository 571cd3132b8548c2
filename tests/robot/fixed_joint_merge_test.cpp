// Fixed joints are merged into their parent body: total mass, COM and inertia are preserved and
// the merged links stay reachable as frames.
#include <gtest/gtest.h>

#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "orbitank/robot/robot_loader.hpp"
#include "robot_test_util.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;

std::string Num(double x) {
  char buf[32];
  std::snprintf(buf, sizeof(buf), "%.17g", x);
  return buf;
}

// "l3", "j3" ... (snprintf: GCC 12 warns falsely on "l" + std::to_string(k) under -O3).
std::string Name(char prefix, int k) {
  char buf[16];
  std::snprintf(buf, sizeof(buf), "%c%d", prefix, k);
  return buf;
}

Matrix3 Rpy(double r, double p, double y) {
  return (Eigen::AngleAxisd(y, Vector3::UnitZ()) * Eigen::AngleAxisd(p, Vector3::UnitY()) *
          Eigen::AngleAxisd(r, Vector3::UnitX()))
      .toRotationMatrix();
}

std::string Yaml(const std::vector<std::string>& joints, const std::string& tcp_link) {
  std::string names;
  for (const auto& j : joints) names += (names.empty() ? "" : ", ") + j;
  return "base:\n  type: floating\n  mass: 50.0\n  com: [0.1, -0.05, 0.02]\n"
         "  inertia: [4.0, 5.0, 6.0]\n  mount: {xyz: [0.3, 0.1, 0.4], rpy: [0.2, -0.1, 0.3]}\n"
         "joints:\n  names: [" + names + "]\n  stiffness: 1.0e4\n  motor_inertia: 0.5\n"
         "tcp:\n  link: " + tcp_link + "\n";
}

// --- hand-derived case -----------------------------------------------------------------------
// Link l1 (2 kg, COM (0, 0, 0.1), diag(0.01, 0.02, 0.03)) carries, through a fixed joint at
// xyz (0.2, 0, 0.1), rpy (0, 0, pi/2), link l1b (1 kg, COM (0.1, 0, 0) in l1b, diag(0.004, 0.005,
// 0.006)). In l1's frame the l1b COM is at (0.2, 0.1, 0.1) and its inertia is diag(0.005, 0.004,
// 0.006). Combined: m = 3, c = (1/15, 1/30, 1/10); parallel-axis terms (worked by hand):
//   l1 : d = (-1/15, -1/30, 0): xx 1/450, yy 2/225, zz 1/90, xy -1/225
//   l1b: d = ( 2/15,  1/15, 0): xx 1/225, yy 4/225, zz 1/45, xy -2/225
// so I_c = [[0.015 + 3/450, -3/225, 0], [-3/225, 0.024 + 6/225, 0], [0, 0, 0.036 + 3/90]].
// Joint j2 (axis x) sits at xyz (0, 0, 0.3) in l1b, i.e. at (0.2, 0, 0.4), rpy (0, 0, pi/2) in l1.
const char* kInertial1 = R"(<inertial><origin xyz="0 0 0.1"/><mass value="2"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.02" iyz="0" izz="0.03"/></inertial>)";
const char* kInertial2 = R"(<inertial><origin xyz="0 0 0.2" rpy="0.3 0.2 0.1"/><mass value="1.5"/>
      <inertia ixx="0.02" ixy="0.001" ixz="0" iyy="0.03" iyz="0" izz="0.04"/></inertial>)";
const char* kMount = R"(<link name="root"><inertial><mass value="1"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.01" iyz="0" izz="0.01"/></inertial></link>)";
const char* kLimit = R"(<limit lower="-3" upper="3" effort="10" velocity="1"/>)";

std::string UrdfWithFixedJoint() {
  return std::string("<robot name=\"a\">") + kMount +
         "<link name=\"l1\">" + kInertial1 + "</link>"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"root\"/><child link=\"l1\"/>"
         "<origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>" + kLimit + "</joint>"
         "<link name=\"l1b\"><inertial><origin xyz=\"0.1 0 0\"/><mass value=\"1\"/>"
         "<inertia ixx=\"0.004\" ixy=\"0\" ixz=\"0\" iyy=\"0.005\" iyz=\"0\" izz=\"0.006\"/>"
         "</inertial></link>"
         "<joint name=\"fix\" type=\"fixed\"><parent link=\"l1\"/><child link=\"l1b\"/>"
         "<origin xyz=\"0.2 0 0.1\" rpy=\"0 0 " + Num(kPi / 2) + "\"/></joint>"
         "<link name=\"l2\">" + kInertial2 + "</link>"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1b\"/><child link=\"l2\"/>"
         "<origin xyz=\"0 0 0.3\"/><axis xyz=\"1 0 0\"/>" + kLimit + "</joint></robot>";
}

std::string UrdfMergedByHand() {
  const double ixx = 0.015 + 3.0 / 450, iyy = 0.024 + 6.0 / 225, izz = 0.036 + 3.0 / 90;
  const double ixy = -3.0 / 225;
  return std::string("<robot name=\"b\">") + kMount +
         "<link name=\"l1\"><inertial><origin xyz=\"" + Num(1.0 / 15) + " " + Num(1.0 / 30) +
         " 0.1\"/><mass value=\"3\"/><inertia ixx=\"" + Num(ixx) + "\" ixy=\"" + Num(ixy) +
         "\" ixz=\"0\" iyy=\"" + Num(iyy) + "\" iyz=\"0\" izz=\"" + Num(izz) +
         "\"/></inertial></link>"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"root\"/><child link=\"l1\"/>"
         "<origin xyz=\"0 0 0.1\"/><axis xyz=\"0 0 1\"/>" + kLimit + "</joint>"
         "<link name=\"l2\">" + kInertial2 + "</link>"
         "<joint name=\"j2\" type=\"revolute\"><parent link=\"l1\"/><child link=\"l2\"/>"
         "<origin xyz=\"0.2 0 0.4\" rpy=\"0 0 " + Num(kPi / 2) + "\"/><axis xyz=\"1 0 0\"/>" +
         kLimit + "</joint></robot>";
}

TEST(FixedJointMerge, MatchesHandMergedUrdf) {
  const Robot a = LoadRobotFromStrings(UrdfWithFixedJoint(), Yaml({"j1", "j2"}, "l1b"), "a.urdf",
                                       "a.yaml");
  const Robot b = LoadRobotFromStrings(UrdfMergedByHand(), Yaml({"j1", "j2"}, "l1"), "b.urdf",
                                       "b.yaml");
  const Model& ma = a.model;
  const Model& mb = b.model;
  ASSERT_EQ(ma.nbodies, 3);
  ASSERT_EQ(mb.nbodies, 3);
  for (int i = 0; i < 3; ++i) {
    EXPECT_NEAR(ma.inertia[i].mass, mb.inertia[i].mass, 1e-14) << i;
    EXPECT_NEAR((ma.inertia[i].com - mb.inertia[i].com).norm(), 0.0, 1e-14) << i;
    EXPECT_NEAR((ma.inertia[i].inertia_com - mb.inertia[i].inertia_com).cwiseAbs().maxCoeff(), 0.0,
                1e-14)
        << i;
    EXPECT_TRUE(ma.X_PJ[i].isApprox(mb.X_PJ[i], 1e-14)) << i;
    EXPECT_NEAR((ma.axis[i] - mb.axis[i]).norm(), 0.0, 1e-15) << i;
  }
  EXPECT_NEAR(ma.inertia[1].mass, 3.0, 1e-15);
  // The merged link is a frame on body 1; the TCP there matches the hand-placed one.
  const int f = ma.FrameIndex("l1b");
  ASSERT_GE(f, 0);
  EXPECT_EQ(ma.frames[f].body, 1);
  EXPECT_NEAR((ma.frames[f].X_BF.translation() - Vector3(0.2, 0, 0.1)).norm(), 0.0, 1e-15);
  EXPECT_TRUE(ma.frames[f].X_BF.linear().isApprox(Rpy(0, 0, kPi / 2), 1e-15));
  // The root link sits at the mount pose in the base and is merged into the base body.
  const int r = ma.FrameIndex("root");
  EXPECT_EQ(ma.frames[r].body, 0);
  EXPECT_TRUE(ma.frames[r].X_BF.linear().isApprox(Rpy(0.2, -0.1, 0.3), 1e-15));
  EXPECT_NEAR(ma.inertia[0].mass, 51.0, 1e-13);
}

// --- random trees ----------------------------------------------------------------------------
struct RawLink {
  int parent = -1;
  std::string joint_type;  // revolute, continuous, prismatic, fixed
  Vector3 xyz, rpy, axis;
  bool has_inertial = true;
  double mass = 0.0;
  Vector3 com, inertial_rpy;
  Matrix3 I;  // about COM, inertial-frame axes
};

// Whole-system mass, first moment and inertia about the base origin, in base axes.
struct Totals {
  double mass = 0.0;
  Vector3 h = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();
  void Add(double m, const Vector3& c, const Matrix3& Ic) {
    mass += m;
    h += m * c;
    I += Ic + m * (c.squaredNorm() * Matrix3::Identity() - c * c.transpose());
  }
};

TEST(FixedJointMerge, RandomTreesPreserveMassComAndInertia) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::uniform_real_distribution<double> pos(0.1, 1.0);
  const Isometry3 X_base_mount = [] {
    Isometry3 X = Isometry3::Identity();
    X.linear() = Rpy(0.2, -0.1, 0.3);
    X.translation() = Vector3(0.3, 0.1, 0.4);
    return X;
  }();
  int loaded = 0, with_fixed = 0;
  for (int trial = 0; trial < 20; ++trial) {
    const int n = 4 + trial % 6;
    std::vector<RawLink> links(n);
    std::vector<std::string> moving;
    for (int k = 0; k < n; ++k) {
      RawLink& l = links[k];
      if (k > 0) {
        l.parent = std::uniform_int_distribution<int>(0, k - 1)(rng);
        const char* types[] = {"revolute", "continuous", "prismatic", "fixed", "fixed"};
        l.joint_type = types[std::uniform_int_distribution<int>(0, 4)(rng)];
        l.xyz = Vector3(u(rng), u(rng), u(rng)) * 0.3;
        l.rpy = Vector3(u(rng), u(rng), u(rng)) * kPi;
        l.axis = Vector3(u(rng), u(rng), u(rng)).normalized();
        if (l.joint_type != "fixed") moving.push_back(Name('j', k));
      }
      l.has_inertial = !(l.joint_type == "fixed" && k % 3 == 0);  // some massless fixed frames
      l.mass = pos(rng) * 3.0;
      l.com = Vector3(u(rng), u(rng), u(rng)) * 0.2;
      l.inertial_rpy = Vector3(u(rng), u(rng), u(rng)) * kPi;
      const double a = pos(rng), b = pos(rng), c = pos(rng);
      const Matrix3 R = Rpy(u(rng) * kPi, u(rng) * kPi, u(rng) * kPi);
      l.I = 0.01 * R * Vector3(a + b, b + c, a + c).asDiagonal() * R.transpose();
      l.I = 0.5 * (l.I + l.I.transpose());
    }
    if (moving.empty()) continue;
    std::string urdf = "<robot name=\"random\">";
    for (int k = 0; k < n; ++k) {
      const RawLink& l = links[k];
      urdf += "<link name=\"" + Name('l', k) + "\">";
      if (l.has_inertial) {
        urdf += "<inertial><origin xyz=\"" + Num(l.com.x()) + " " + Num(l.com.y()) + " " +
                Num(l.com.z()) + "\" rpy=\"" + Num(l.inertial_rpy.x()) + " " +
                Num(l.inertial_rpy.y()) + " " + Num(l.inertial_rpy.z()) + "\"/><mass value=\"" +
                Num(l.mass) + "\"/><inertia ixx=\"" + Num(l.I(0, 0)) + "\" ixy=\"" +
                Num(l.I(0, 1)) + "\" ixz=\"" + Num(l.I(0, 2)) + "\" iyy=\"" + Num(l.I(1, 1)) +
                "\" iyz=\"" + Num(l.I(1, 2)) + "\" izz=\"" + Num(l.I(2, 2)) + "\"/></inertial>";
      }
      urdf += "</link>";
      if (k > 0) {
        urdf += "<joint name=\"" + Name('j', k) + "\" type=\"" + l.joint_type +
                "\"><parent link=\"" + Name('l', l.parent) + "\"/><child link=\"" +
                Name('l', k) + "\"/><origin xyz=\"" + Num(l.xyz.x()) + " " +
                Num(l.xyz.y()) + " " + Num(l.xyz.z()) + "\" rpy=\"" + Num(l.rpy.x()) + " " +
                Num(l.rpy.y()) + " " + Num(l.rpy.z()) + "\"/><axis xyz=\"" + Num(l.axis.x()) +
                " " + Num(l.axis.y()) + " " + Num(l.axis.z()) + "\"/>" +
                (l.joint_type == "fixed" ? "" : kLimit) + "</joint>";
      }
    }
    urdf += "</robot>";
    // Every moving link has an inertial (only some fixed ones are massless), so this loads.
    const Robot robot = LoadRobotFromStrings(urdf, Yaml(moving, Name('l', n - 1)),
                                             "random.urdf", "random.yaml");
    ++loaded;
    const Model& m = robot.model;
    ASSERT_EQ(m.njoints, static_cast<int>(moving.size()));
    if (m.njoints < n - 1) ++with_fixed;
    for (int i = 1; i < m.nbodies; ++i) ASSERT_LT(m.parent[i], i);

    for (int sample = 0; sample < 3; ++sample) {
      VectorX qj(m.njoints);
      for (int j = 0; j < m.njoints; ++j) qj[j] = u(rng) * 2.0;
      // Raw link poses by an independent chain product over the URDF data (fixed joints included).
      std::vector<Isometry3> X(n);
      Totals raw;
      raw.Add(50.0, Vector3(0.1, -0.05, 0.02), Vector3(4, 5, 6).asDiagonal());
      for (int k = 0; k < n; ++k) {
        const RawLink& l = links[k];
        if (k == 0) {
          X[0] = X_base_mount;
        } else {
          Isometry3 origin = Isometry3::Identity();
          origin.linear() = Rpy(l.rpy.x(), l.rpy.y(), l.rpy.z());
          origin.translation() = l.xyz;
          Isometry3 motion = Isometry3::Identity();
          if (l.joint_type != "fixed") {
            int j = 0;
            while (m.joint_names[j] != Name('j', k)) ++j;
            if (l.joint_type == "prismatic") {
              motion.translation() = qj[j] * l.axis;
            } else {
              motion.linear() = Eigen::AngleAxisd(qj[j], l.axis).toRotationMatrix();
            }
          }
          X[k] = X[l.parent] * origin * motion;
        }
        // The model's frame of this link must sit at the same place.
        const int f = m.FrameIndex(Name('l', k));
        ASSERT_GE(f, 0);
        EXPECT_TRUE(testing_util::FramePoseInBase(m, qj, f).isApprox(X[k], 1e-12)) << k;
        if (!l.has_inertial) continue;
        const Matrix3 R = X[k].linear() * Rpy(l.inertial_rpy.x(), l.inertial_rpy.y(),
                                              l.inertial_rpy.z());
        raw.Add(l.mass, X[k] * l.com, R * l.I * R.transpose());
      }
      Totals merged;
      for (int i = 0; i < m.nbodies; ++i) {
        const Isometry3 Xb = testing_util::BodyPoseInBase(m, qj, i);
        const BodyInertia& b = m.inertia[i];
        merged.Add(b.mass, Xb * b.com, Xb.linear() * b.inertia_com * Xb.linear().transpose());
      }
      EXPECT_NEAR(merged.mass, raw.mass, 1e-12 * raw.mass) << "trial " << trial;
      EXPECT_NEAR((merged.h - raw.h).norm(), 0.0, 1e-12 * raw.h.norm()) << "trial " << trial;
      EXPECT_NEAR((merged.I - raw.I).cwiseAbs().maxCoeff(), 0.0, 1e-12 * raw.I.norm())
          << "trial " << trial;
    }
  }
  EXPECT_GE(loaded, 18);
  EXPECT_GE(with_fixed, 10);  // the trees really exercise the merging
}

}  // namespace
}  // namespace orbitank
