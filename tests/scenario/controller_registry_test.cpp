// Controllers chosen by name: the registry creates the scenario's controller.type, the worked
// example of docs/adding_a_controller.md (examples/joint_pd) runs from a scenario string, and
// `orbitank check` (CheckScenario) rejects exactly what a run rejects, with the same message.
#include <gtest/gtest.h>

#include <string>
#include <tuple>
#include <vector>

#include "joint_pd_controller.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/scenario/controller_registry.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

void ExpectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

std::string LoadError(const std::string& yaml) {
  try {
    LoadScenarioString(yaml, "t.yaml");
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

/// The messages of `orbitank check` (load + CheckScenario) and `orbitank run` (load +
/// RunScenario) for one built-in scenario with overrides. A value that needs no robot is
/// rejected by the load both share; one that needs the robot by CheckScenario and RunScenario.
std::pair<std::string, std::string> CheckAndRunErrors(const std::vector<std::string>& sets) {
  std::vector<std::string> all = {"duration=0.01"};
  all.insert(all.end(), sets.begin(), sets.end());
  std::string check, run;
  try {
    CheckScenario(LoadBuiltinScenario("point_to_point", all).front());
  } catch (const ConfigError& e) {
    check = e.what();
  }
  try {
    RunScenario(LoadBuiltinScenario("point_to_point", all).front());
  } catch (const ConfigError& e) {
    run = e.what();
  }
  EXPECT_FALSE(check.empty()) << "check accepted what it should reject";
  return {check, run};
}

TEST(ControllerRegistry, KnowsTheCascadeAndTheExample) {
  const auto names = ControllerRegistry::Global().Names();
  EXPECT_NE(std::find(names.begin(), names.end(), "cascade"), names.end());
  EXPECT_NE(std::find(names.begin(), names.end(), "joint_pd"), names.end());
  const Scenario s = LoadScenarioString("name: a\n", "t.yaml").front();
  EXPECT_EQ(s.controller.type, "cascade");
  EXPECT_NE(s.controller.As<CascadeParams>(), nullptr);
  EXPECT_EQ(s.controller.As<JointPdParams>(), nullptr);
}

TEST(ControllerRegistry, UnknownTypeAndForeignKeysAreErrors) {
  const std::string e = LoadError("name: a\ncontroller:\n  type: nope\n");
  ExpectContains(e, "t.yaml:3:");
  ExpectContains(e, "controller.type: unknown controller type 'nope' (known: cascade");
  // The keys are those of the named type: a cascade key is unknown to joint_pd.
  ExpectContains(LoadError("controller: {type: joint_pd, k_t: [1]}\n"),
                 "controller.k_t: unknown key");
  ExpectContains(LoadError("controller: {type: joint_pd, damping: -1}\n"),
                 "controller.damping: must be >= 0, got -1");
}

TEST(ControllerRegistry, TheExampleRunsFromAScenario) {
  const Scenario s = LoadScenarioString(
                         "name: pd\nduration: 0.5\n"
                         "controller: {type: joint_pd, stiffness: 300, damping: 60}\n"
                         "trajectory: {kind: hold}\n",
                         "pd.yaml")
                         .front();
  ASSERT_NE(s.controller.As<JointPdParams>(), nullptr);
  EXPECT_EQ(s.controller.As<JointPdParams>()->stiffness, 300.0);
  // The written scenario names the type and reads back the same.
  const std::string yaml = ScenarioToYaml(s);
  ExpectContains(yaml, "type: joint_pd");
  const Scenario again = LoadScenarioString(yaml, "again.yaml").front();
  EXPECT_EQ(again.controller.As<JointPdParams>()->damping, 60.0);

  const RunResult r = RunScenario(s);
  EXPECT_EQ(r.status, RunStatus::kCompleted) << r.message;
  EXPECT_NEAR(r.metrics.simulated_time, 0.5, 1e-9);
  // At rest in orbit (no gravity) the PD holds the start configuration: the TCP stays put.
  EXPECT_LT(r.metrics.max_position_error, 1e-3);
}

TEST(CheckRejectsWhatRunRejects, PerJointSizeAgainstTheRobot) {
  const auto [check, run] = CheckAndRunErrors({"controller.k_t=[1, 2, 3]"});
  ExpectContains(check, "--set controller.k_t=[1, 2, 3]");
  ExpectContains(check, "controller.k_t: 3 values given, the robot has 7 joints");
  EXPECT_EQ(check, run);
}

TEST(CheckRejectsWhatRunRejects, TankBandsThatOverlap) {
  // Loads (initial > epsilon, max >= initial), but the valve bands of (35) overlap.
  const auto [check, run] =
      CheckAndRunErrors({"controller.tank.max_energy=0.25", "controller.tank.initial_energy=0.2"});
  ExpectContains(check,
                 "controller.tank.max_energy: must exceed epsilon + 2 band (0.3 J), got 0.25");
  EXPECT_EQ(check, run);
}

TEST(CheckRejectsWhatRunRejects, MoreRobotAndRateDependentValues) {
  for (const std::vector<std::string>& sets :
       {std::vector<std::string>{"model.q_init=[0, 0, 0]"},
        std::vector<std::string>{"controller.k_d=[1, 2, 3, 4, 5, 6, 7, 8]"},
        std::vector<std::string>{"controller.k_p=[1, 2]"},
        std::vector<std::string>{"controller.observer_frequency_hz=1500"},
        std::vector<std::string>{"controller.rate_hz=1000", "plant.rate_hz=2000",
                                 "output.log_rate_hz=1000", "controller.dtau_filter_hz=600"}}) {
    const auto [check, run] = CheckAndRunErrors(sets);
    EXPECT_EQ(check, run) << sets.front();
  }
  ExpectContains(CheckAndRunErrors({"model.q_init=[0, 0, 0]"}).first,
                 "model.q_init: 3 values given, the robot has 7 joints");
  ExpectContains(CheckAndRunErrors({"controller.observer_frequency_hz=1500"}).first,
                 "controller.observer_frequency_hz: must be in (0, rate_hz/4), got 1500");
}

TEST(CheckRejectsWhatRunRejects, PlantKeys) {
  // The plant's options are the scenario's plant section: one rule, one message, known to check
  // (the robot's frame names too) and to run alike.
  auto [check, run] = CheckAndRunErrors({"plant.wrenches=[{frame: no_such_frame, duration: 0.1}]"});
  ExpectContains(check, "plant.wrenches[0].frame: unknown frame 'no_such_frame'");
  ExpectContains(check, "--set plant.wrenches=");
  EXPECT_EQ(check, run);
  std::tie(check, run) = CheckAndRunErrors({"plant.walls=[{stiffness: -1}]"});
  ExpectContains(check, "plant.walls[0].stiffness: must be >= 0, got -1");
  EXPECT_EQ(check, run);
  std::tie(check, run) = CheckAndRunErrors({"plant.sensors.delay_ticks=-1"});
  ExpectContains(check, "plant.sensors.delay_ticks: must be in [0, 100000], got -1");
  EXPECT_EQ(check, run);
  // An empty frame is the TCP: valid on a robot that has one.
  EXPECT_NO_THROW(CheckScenario(
      LoadBuiltinScenario("point_to_point", {"plant.walls=[{anchor: frame_start}]"}).front()));
}

// Values that load but make no physical sense are refused by check and run alike, with the bound
// and its reason (plant_options.hpp, docs/scenarios.md#bounds); a value at the bound passes.
TEST(CheckRejectsAbsurdValues, MeasurementDelayBeyondTenMilliseconds) {
  auto [check, run] = CheckAndRunErrors({"plant.sensors.delay_ticks=100000"});
  ExpectContains(check, "plant.sensors.delay_ticks: must be at most 40 ticks (10 ms at 4000 Hz");
  EXPECT_EQ(check, run);
  std::tie(check, run) = CheckAndRunErrors({"plant.sensors.delay_ticks=41"});
  ExpectContains(check, "got 41");
  // The bound is in time: at 1 kHz 10 ms are 10 ticks.
  std::tie(check, run) =
      CheckAndRunErrors({"controller.rate_hz=1000", "plant.rate_hz=2000", "output.log_rate_hz=25",
                         "controller.observer_frequency_hz=10", "plant.sensors.delay_ticks=11"});
  ExpectContains(check, "must be at most 10 ticks (10 ms at 1000 Hz");
  EXPECT_NO_THROW(CheckScenario(
      LoadBuiltinScenario("point_to_point", {"plant.sensors.delay_ticks=40"}).front()));
  // A delay fault: at most 1 s.
  std::tie(check, run) = CheckAndRunErrors(
      {"faults=[{kind: delay, channel: theta, joint: 1, delay_ticks: 4001, start: 0.001}]"});
  ExpectContains(check, "faults[0].delay_ticks: must be at most 4000 ticks (1 s at 4000 Hz");
  EXPECT_EQ(check, run);
}

TEST(CheckRejectsAbsurdValues, BaseLighterThanATenthOfTheArm) {
  // The built-in arm (links 1-7) weighs 25.61 kg: the floor is 2.561 kg.
  auto [check, run] = CheckAndRunErrors({"model.base_mass=1e-9"});
  ExpectContains(check, "--set model.base_mass=1e-9");  // where it was set
  ExpectContains(check,
                 "model.base_mass: must be at least 0.1 x the arm's mass (2.561 kg for its "
                 "25.61 kg");
  EXPECT_EQ(check, run);
  EXPECT_NO_THROW(
      CheckScenario(LoadBuiltinScenario("point_to_point", {"model.base_mass=2.6"}).front()));
  // The same floor for the perturbed plant: base x base_mass_scale against the heaviest arm.
  std::tie(check, run) =
      CheckAndRunErrors({"model.base_mass=40", "plant.perturbation.base_mass_scale=0.1",
                         "plant.perturbation.link_mass_scale=2"});
  ExpectContains(check,
                 "plant.perturbation.base_mass_scale: leaves a base of 4 kg for an arm of "
                 "up to 51.22 kg");
  EXPECT_EQ(check, run);
}

TEST(CheckRejectsAbsurdValues, PerturbationScalesBeyondAFactorOfTen) {
  for (const char* key : {"link_mass_scale", "stiffness_scale", "motor_inertia_scale"}) {
    for (const char* value : {"1e-9", "11"}) {
      const auto [check, run] =
          CheckAndRunErrors({std::string("plant.perturbation.") + key + "=" + value});
      ExpectContains(check, std::string("plant.perturbation.") + key + ": must be in [0.1, 10]");
      EXPECT_EQ(check, run);
    }
  }
  const auto [check, run] = CheckAndRunErrors({"plant.perturbation.friction_scale=1e6"});
  ExpectContains(check, "plant.perturbation.friction_scale: must be in [0, 10]");
  EXPECT_NO_THROW(CheckScenario(
      LoadBuiltinScenario("point_to_point", {"plant.perturbation.friction_scale=0"}).front()));
}

TEST(CheckRejectsAbsurdValues, SensorNoiseThatDrownsTheSignal) {
  for (const auto& [key, limit] :
       {std::pair{"theta", "0.01"}, std::pair{"tau", "10"}, std::pair{"base_position", "0.05"},
        std::pair{"ft_force", "100"}}) {
    const std::string set = std::string("plant.sensors.") + key + ".noise_stddev=1e3";
    const auto [check, run] = CheckAndRunErrors({set});
    ExpectContains(check, std::string("plant.sensors.") + key + ".noise_stddev: must be <= " +
                              limit + " (the channel would no longer measure");
    EXPECT_EQ(check, run);
  }
  const auto [check, run] = CheckAndRunErrors({"plant.sensors.tau.quantum=50"});
  ExpectContains(check, "plant.sensors.tau.quantum: must be <= 10");
}

TEST(CheckRejectsWhatRunRejects, ValidScenariosPassBoth) {
  for (const auto& name : BuiltinScenarioNames())
    for (const auto& s : LoadBuiltinScenario(name)) EXPECT_NO_THROW(CheckScenario(s)) << name;
}

}  // namespace
}  // namespace orbitank
