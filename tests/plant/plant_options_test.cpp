// PlantOptions::Validate (src/plant/plant_options.cpp): the plant rejects bad options with the
// key path of the failing value, and Validate alone rejects the same (no robot needed except for
// frame names).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

// The message of the ConfigError that f throws ("" if none).
std::string ErrorOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "";
}

std::string PlantError(const PlantOptions& options) {
  return ErrorOf([&] { Plant plant(LoadBuiltinRobot(), options); });
}

PlantOptions WithWall(double stiffness) {
  PlantOptions o;
  WallContact w;
  w.frame = "tcp";
  w.law.stiffness = stiffness;
  o.walls.push_back(w);
  return o;
}

TEST(PlantOptions, DefaultsAreValid) {
  EXPECT_NO_THROW(PlantOptions{}.Validate(ParamPath("plant")));
  EXPECT_EQ(PlantError(PlantOptions{}), "");
  EXPECT_EQ(PlantError(WithWall(2000.0)), "");
}

TEST(PlantOptions, NegativeContactStiffnessNamesTheKey) {
  const std::string e = PlantError(WithWall(-1.0));
  EXPECT_NE(e.find("plant.walls[0].stiffness: must be >= 0, got -1"), std::string::npos) << e;
  EXPECT_EQ(ErrorOf([] { WithWall(-1.0).Validate(ParamPath("plant")); }), e);
}

TEST(PlantOptions, NegativeDelayNamesTheKey) {
  PlantOptions o;
  o.sensors.delay_ticks = -1;
  const std::string e = PlantError(o);
  EXPECT_NE(e.find("plant.sensors.delay_ticks: must be in [0, 100000], got -1"), std::string::npos)
      << e;
  EXPECT_EQ(ErrorOf([&] { o.Validate(ParamPath("plant")); }), e);
}

TEST(PlantOptions, NegativeChannelNoiseNamesTheChannel) {
  PlantOptions o;
  o.sensors.dtau.noise_stddev = -0.5;
  const std::string e = PlantError(o);
  EXPECT_NE(e.find("plant.sensors.dtau.noise_stddev: must be >= 0, got -0.5"), std::string::npos)
      << e;
}

TEST(PlantOptions, UnknownWrenchFrameNeedsTheRobot) {
  PlantOptions o;
  ExternalWrenchScript w;
  w.frame = "no_such_frame";
  w.duration = 0.1;
  o.wrenches.push_back(w);
  // Without the robot's frames Validate cannot know; with them it rejects like the plant.
  EXPECT_NO_THROW(o.Validate(ParamPath("plant")));
  ParamContext ctx;
  ctx.has_frame = [](const std::string& f) { return f == "tcp"; };
  const std::string e = ErrorOf([&] { o.Validate(ParamPath("plant"), ctx); });
  EXPECT_NE(e.find("plant.wrenches[0].frame: unknown frame 'no_such_frame'"), std::string::npos)
      << e;
  EXPECT_EQ(PlantError(o), e);
}

TEST(PlantOptions, RampNeedsRiseTime) {
  PlantOptions o;
  ExternalWrenchScript w;
  w.frame = "tcp";
  w.kind = WrenchProfile::kRamp;
  o.wrenches.push_back(w);
  EXPECT_NE(PlantError(o).find("plant.wrenches[0].duration: a ramp needs a rise time > 0"),
            std::string::npos);
}

TEST(PlantOptions, TargetIsCheckedOnlyWhenEnabled) {
  PlantOptions o;
  o.target.frame = "tcp";
  o.target.mass = -1.0;
  EXPECT_EQ(PlantError(o), "");
  o.target.enabled = true;
  EXPECT_NE(PlantError(o).find("plant.target.mass: must be > 0, got -1"), std::string::npos);
  o.target.mass = 50.0;
  o.target.inertia(0, 1) = 1.0;  // not symmetric
  EXPECT_NE(PlantError(o).find("plant.target.inertia: must be symmetric positive definite"),
            std::string::npos);
}

TEST(PlantOptions, TimingAndPerturbation) {
  PlantOptions o;
  o.substeps = 0;
  EXPECT_NE(PlantError(o).find("plant.substeps: must be in [1, 1000], got 0"), std::string::npos);
  o = PlantOptions{};
  o.perturbation.stiffness_scale = 0.0;
  EXPECT_NE(PlantError(o).find("plant.perturbation.stiffness_scale: must be in [0.1, 10]"),
            std::string::npos);
  o = PlantOptions{};
  o.base_attitude_control.kd = -1.0;
  EXPECT_NE(PlantError(o).find("plant.base_attitude_control.kd: must be >= 0, got -1"),
            std::string::npos);
}

// The TCP's position with the robot at rest in its home pose (computed here from the model).
Vector3 TcpAtHome(const Robot& robot) {
  VectorX q = robot.model.Neutral();
  q.segment(robot.model.joint_q_offset(), robot.model.njoints) = robot.q_home;
  Data data(robot.model);
  ForwardKinematics(robot.model, data, q);
  return data.X_WF[static_cast<std::size_t>(robot.model.tcp_frame)].translation();
}

TEST(PlantOptions, AnchoredContactsStartAtTheFrameAndAnEmptyFrameIsTheTcp) {
  const Robot robot = LoadBuiltinRobot();
  const Vector3 tcp = TcpAtHome(robot);
  PlantOptions o;
  WallContact w;  // frame "" = the TCP
  w.anchor = ContactAnchor::kFrameStart;
  w.point_W = Vector3(0.0, 0.0, -0.03);
  w.normal_W = Vector3(0.0, 0.0, 2.0);
  o.walls.push_back(w);
  o.target.enabled = true;
  o.target.anchor = ContactAnchor::kFrameStart;
  o.target.position_W = Vector3(0.5, 0.0, 0.0);
  const Plant plant(robot, o);
  const WallContact& wall = plant.options().walls.front();
  EXPECT_EQ(wall.anchor, ContactAnchor::kWorld);  // resolved once, at construction
  EXPECT_TRUE(wall.point_W.isApprox(tcp + Vector3(0.0, 0.0, -0.03), 1e-15));
  EXPECT_TRUE(wall.normal_W.isApprox(Vector3::UnitZ(), 1e-15));
  EXPECT_TRUE(plant.options().target.position_W.isApprox(tcp + Vector3(0.5, 0.0, 0.0), 1e-15));
  // The TCP is 3 cm above the wall: no force at rest.
  EXPECT_EQ(plant.ExternalWrenchOnTcp(), Vector6::Zero());
  // World anchoring keeps the point as given.
  o.walls.front().anchor = ContactAnchor::kWorld;
  EXPECT_TRUE(Plant(robot, o).options().walls.front().point_W.isApprox(w.point_W, 1e-15));
}

TEST(PlantOptions, OneContactDefaultForWallsAndTarget) {
  // Both hold the one ContactLaw; its defaults are the documented ones.
  EXPECT_EQ(WallContact{}.law.stiffness, TargetBody{}.law.stiffness);
  EXPECT_EQ(WallContact{}.law.damping, TargetBody{}.law.damping);
  EXPECT_EQ(WallContact{}.law.stiffness, 2000.0);
  EXPECT_EQ(WallContact{}.law.damping, 50.0);
}

TEST(PlantOptions, RandomPerturbationIsSeededAndWithinItsRange) {
  const Robot robot = LoadBuiltinRobot();
  PlantOptions o;
  o.perturbation.random_range = 0.2;
  o.seed = 3;
  const Robot a = PlantRobot(robot, o), b = PlantRobot(robot, o);
  const Plant plant(robot, o);
  bool changed = false;
  for (int j = 0; j < robot.model.njoints; ++j) {
    const double k = a.drives[j].stiffness / robot.drives[j].stiffness;
    EXPECT_GE(k, 0.8);
    EXPECT_LE(k, 1.2);
    changed = changed || k != 1.0;
    EXPECT_EQ(a.drives[j].stiffness, b.drives[j].stiffness);              // same seed, same draw
    EXPECT_EQ(plant.robot().drives[j].stiffness, a.drives[j].stiffness);  // what the plant runs
  }
  EXPECT_TRUE(changed);
  EXPECT_EQ(plant.robot().model.inertia[0].mass, robot.model.inertia[0].mass);  // base: no draw
  o.seed = 4;
  EXPECT_NE(PlantRobot(robot, o).drives[0].stiffness, a.drives[0].stiffness);
  o.perturbation.random_range = 0.95;
  EXPECT_NE(PlantError(o).find("plant.perturbation.random_range: must be in [0, 0.9)"),
            std::string::npos);
}

TEST(PlantOptions, EmptyFrameNeedsATcp) {
  Robot robot = LoadBuiltinRobot();
  robot.model.tcp_frame = -1;
  PlantOptions o;
  o.walls.push_back(WallContact{});
  const std::string e = ErrorOf([&] { Plant plant(robot, o); });
  EXPECT_NE(e.find("plant.walls[0].frame: empty (the TCP), but the robot has no TCP frame"),
            std::string::npos)
      << e;
}

}  // namespace
}  // namespace orbitank
