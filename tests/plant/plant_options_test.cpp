// PlantOptions::Validate (src/plant/plant_options.cpp): the plant rejects bad options with the
// key path of the failing value, and Validate alone rejects the same (no robot needed except for
// frame names).
#include <gtest/gtest.h>

#include <functional>
#include <string>

#include "orbitank/common/error.hpp"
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
  w.stiffness = stiffness;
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
  EXPECT_NE(PlantError(o).find("plant.perturbation.stiffness_scale: must be > 0, got 0"),
            std::string::npos);
  o = PlantOptions{};
  o.base_attitude_control.kd = -1.0;
  EXPECT_NE(PlantError(o).find("plant.base_attitude_control.kd: must be >= 0, got -1"),
            std::string::npos);
}

}  // namespace
}  // namespace orbitank
