// Sense + Step allocate nothing after construction, with every feature switched on.
#include <gtest/gtest.h>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

class ZeroController final : public Controller {
 public:
  void Activate(const Measurement&) override {}
  std::uint32_t Update(const Measurement& m, double, Command* cmd) override {
    cmd->u = -5.0 * m.dtheta;
    return kControlOk;
  }
  const char* name() const override { return "zero"; }
};

void RunAllocationFree(FrictionModel friction, PlantIntegrator integrator = PlantIntegrator::kRk4) {
  const Robot robot = LoadBuiltinRobot();
  PlantOptions o;
  o.friction_model = friction;
  o.integrator = integrator;
  if (integrator == PlantIntegrator::kMultirate) o.substeps = 7;
  o.base_attitude_control.enabled = true;
  o.sensors.delay_ticks = 2;
  o.sensors.theta.noise_stddev = 1e-5;
  o.sensors.tau.quantum = 0.01;
  o.sensors.base_attitude.noise_stddev = 1e-5;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kRamp;
  w.duration = 0.01;
  w.wrench << 1, 2, 3, 0.1, 0.2, 0.3;
  o.wrenches.push_back(w);
  Data d(robot.model);
  VectorX q = robot.model.Neutral();
  q.tail(7) = robot.q_home;
  ForwardKinematics(robot.model, d, q);
  const Vector3 tcp = d.X_WF[robot.model.tcp_frame].translation();
  WallContact wall;
  wall.frame = "tcp";
  wall.point_W = tcp - Vector3(0.001, 0, 0);  // tcp 1 mm inside
  wall.normal_W = -Vector3::UnitX();
  wall.law.friction = 0.2;
  o.walls.push_back(wall);
  o.target.enabled = true;
  o.target.frame = "tcp";
  o.target.position_W = tcp + Vector3(0.0, 0.0, 0.29);
  Plant plant(robot, o);
  Measurement m;
  m.Resize(7);
  Command cmd;
  cmd.Resize(7);
  ZeroController controller;
  plant.Sense(&m);
  testing::AllocationCounter counter;
  for (int k = 0; k < 200; ++k) {
    plant.Sense(&m);
    cmd.u.setConstant(20.0 * (k % 7 - 3));
    ASSERT_EQ(plant.Step(cmd), PlantStatus::kOk);
    ASSERT_EQ(plant.RunTick(controller, &m, &cmd), PlantStatus::kOk);
  }
  (void)plant.ExternalWrenchOnTcp();
  (void)plant.TotalMomentum();
  EXPECT_EQ(counter.count(), 0u);
  EXPECT_TRUE(plant.step_info().contact);
}

TEST(PlantAllocation, SenseAndStepAllocateNothingStickSlip) {
  RunAllocationFree(FrictionModel::kStickSlip);
}
TEST(PlantAllocation, SenseAndStepAllocateNothingLuGre) {
  RunAllocationFree(FrictionModel::kLuGre);
}
// The multirate step (slow terms at 3 nodes, the predictor, the contact sites' positions).
TEST(PlantAllocation, SenseAndStepAllocateNothingMultirate) {
  RunAllocationFree(FrictionModel::kStickSlip, PlantIntegrator::kMultirate);
}

}  // namespace
}  // namespace orbitank
