// Contact: a wall contact at rest gives the static force of its stiffness; a free-floating
// target conserves the total momentum of robot + target; a scripted pulse gives its impulse.
#include <gtest/gtest.h>

#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "plant_test_robots.hpp"

namespace orbitank {
namespace {

TEST(Contact, WallAtRestGivesStiffnessTimesPenetration) {
  // Prismatic joint along x pushing its tcp into a wall at x = 0.1 (outward normal -x).
  Robot robot = testing::OneJointRobot(/*m=*/2.0, /*B=*/1.0, /*K=*/2e4, JointType::kPrismatic);
  robot.drives[0].joint_damping = 40.0;
  PlantOptions options;
  WallContact wall;
  wall.frame = "tcp";
  wall.point_W = Vector3(0.1, 0.0, 0.0);
  wall.normal_W = Vector3(-1.0, 0.0, 0.0);
  wall.law.stiffness = 5e3;
  wall.law.damping = 150.0;
  wall.law.friction = 0.3;
  options.walls.push_back(wall);
  Plant plant(robot, options);
  PlantState s = plant.RestState(VectorX::Constant(1, 0.09));
  plant.Reset(s);
  Command cmd;
  cmd.Resize(1);
  const double push = 60.0;  // [N]
  cmd.u[0] = push;
  for (int k = 0; k < 4 * 4000; ++k) ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
  ASSERT_LT(std::abs(plant.state().v[0]), 1e-9) << "settled";
  const double x = plant.data().X_WF[0].translation().x();
  const double penetration = x - 0.1;
  ASSERT_GT(penetration, 0.0);
  const Vector6 F = plant.ExternalWrenchOnTcp();
  // Static force of the stiffness: |F| = k d, along the normal; it balances the push.
  EXPECT_NEAR(F[0], -wall.law.stiffness * penetration, 1e-9 * push);
  EXPECT_NEAR(F[0], -push, 1e-6 * push);
  EXPECT_NEAR(F.tail<5>().norm(), 0.0, 1e-12);
  EXPECT_NEAR(plant.energy().contact_potential,
              0.5 * wall.law.stiffness * penetration * penetration, 1e-12);
  EXPECT_TRUE(plant.step_info().contact);
  EXPECT_LE(std::abs(plant.energy().Residual()), 1e-6 * plant.energy().actuator_work);
}

// RK4 of the whole system conserves the total momentum to 1e-8; the multirate step
// (plant.integrator: multirate) to its interpolation floor (O(H^3), docs/plant.md "Integrator";
// measured 2.6e-8).
void CheckTargetMomentum(PlantIntegrator integrator, double momentum_tolerance) {
  const Robot robot = LoadBuiltinRobot();
  PlantOptions options;
  options.integrator = integrator;
  options.substeps = integrator == PlantIntegrator::kRk4 ? 2 : 7;
  options.friction = false;
  options.joint_damping = false;
  // Find the TCP at the home pose and place the target 5 cm beyond touching, moving towards it.
  Vector3 tcp;
  {
    Data d(robot.model);
    VectorX q = robot.model.Neutral();
    q.tail(7) = robot.q_home;
    ForwardKinematics(robot.model, d, q);
    tcp = d.X_WF[robot.model.tcp_frame].translation();
  }
  TargetBody& t = options.target;
  t.enabled = true;
  t.frame = "tcp";
  t.mass = 40.0;
  t.inertia = Vector3(2.0, 3.0, 4.0).asDiagonal();
  t.radius = 0.25;
  const Vector3 dir = Vector3(1.0, 0.3, 0.2).normalized();
  t.position_W = tcp + (t.radius + 0.05) * dir + Vector3(0.0, 0.02, 0.0);
  t.attitude = Quaternion(Eigen::AngleAxisd(0.3, Vector3::UnitY()));
  t.twist.head<3>() = t.attitude.conjugate() * (-0.2 * dir);  // body axes
  t.twist.tail<3>() << 0.1, -0.2, 0.3;
  t.law.stiffness = 2e4;
  t.law.damping = 50.0;
  t.law.friction = 0.4;
  Plant plant(robot, options);
  plant.Reset(plant.RestState(robot.q_home));
  const Vector6 h0 = plant.TotalMomentum();
  const Vector3 p_target0 = t.mass * (t.attitude * t.twist.head<3>());
  Command cmd;
  cmd.Resize(7);
  bool touched = false;
  double max_dh = 0.0;
  for (int k = 0; k < 4000; ++k) {  // 1 s
    ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk) << plant.last_error();
    touched = touched || plant.step_info().contact;
    max_dh = std::max(max_dh, (plant.TotalMomentum() - h0).norm());
  }
  EXPECT_TRUE(touched);
  // The collision exchanged momentum: the target's own momentum changed a lot.
  const Vector3 p_target =
      t.mass * (plant.state().target_attitude * plant.state().target_twist.head<3>());
  EXPECT_GT((p_target - p_target0).norm(), 0.2 * p_target0.norm());
  EXPECT_LE(max_dh / h0.norm(), momentum_tolerance);
  EXPECT_GT(plant.energy().contact_dissipation, 0.0);
  const double scale = plant.energy().initial_energy;
  EXPECT_LE(std::abs(plant.energy().Residual()), 1e-6 * scale);
}

TEST(Contact, FloatingTargetConservesTotalMomentumRk4) {
  CheckTargetMomentum(PlantIntegrator::kRk4, 1e-8);
}

TEST(Contact, FloatingTargetConservesTotalMomentumMultirate) {
  CheckTargetMomentum(PlantIntegrator::kMultirate, 1e-7);
}

TEST(Contact, ScriptedPulseDeliversItsImpulse) {
  const Robot robot = LoadBuiltinRobot();
  PlantOptions options;
  options.friction = false;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kPulse;
  w.start = 0.01;
  w.duration = 0.05;  // whole number of substeps: the impulse is exact
  w.wrench << 10.0, -4.0, 6.0, 0.0, 0.0, 0.0;
  options.wrenches.push_back(w);
  Plant plant(robot, options);
  plant.Reset(plant.RestState(robot.q_home));
  Command cmd;
  cmd.Resize(7);
  for (int k = 0; k < 400; ++k) ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
  // Linear momentum of the free-floating system = impulse of the external force.
  const Vector3 p = plant.TotalMomentum().head<3>();
  EXPECT_NEAR((p - w.duration * w.wrench.head<3>()).norm(), 0.0, 1e-9 * w.wrench.norm());
  EXPECT_NE(plant.energy().external_work, 0.0);
  EXPECT_LE(std::abs(plant.energy().Residual()), 1e-6 * std::abs(plant.energy().external_work));
  EXPECT_EQ(plant.ExternalWrenchOnTcp(), Vector6::Zero());  // the pulse is over
}

TEST(Contact, RejectsUnknownFrame) {
  PlantOptions options;
  WallContact wall;
  wall.frame = "no_such_frame";
  options.walls.push_back(wall);
  try {
    Plant plant(LoadBuiltinRobot(), options);
    FAIL() << "expected ConfigError";
  } catch (const ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("no_such_frame"), std::string::npos);
  }
}

}  // namespace
}  // namespace orbitank
