// Scenario files: every built-in one loads, round-trips through the resolved YAML, and bad input
// (unknown keys, wrong types, impossible values, missing files) gives a ConfigError that names
// the file, the line and the key path.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>

#include "orbitank/common/error.hpp"
#include "orbitank/control/control_cascade.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

/// The ConfigError message of loading text (fails the test if it loads).
std::string ErrorOf(const std::string& yaml, const std::vector<std::string>& sets = {}) {
  try {
    LoadScenarioString(yaml, "test.yaml", "", sets);
  } catch (const ConfigError& e) {
    return e.what();
  }
  ADD_FAILURE() << "expected a ConfigError for:\n" << yaml;
  return "";
}

/// The cascade parameters of a scenario (fails the test for another controller type).
const CascadeParams& Cascade(const Scenario& s) {
  const CascadeParams* p = s.controller.As<CascadeParams>();
  EXPECT_NE(p, nullptr) << s.controller.type;
  static const CascadeParams kNone;
  return p != nullptr ? *p : kNone;
}

void ExpectContains(const std::string& text, const std::string& part) {
  EXPECT_NE(text.find(part), std::string::npos) << "'" << part << "' not in: " << text;
}

TEST(ScenarioYaml, EveryBuiltinScenarioLoads) {
  const auto names = BuiltinScenarioNames();
  ASSERT_GE(names.size(), 6u);
  for (const char* expected : {"step_response", "point_to_point", "interaction", "tank_depletion",
                               "full_vs_p4", "robustness"})
    EXPECT_NE(std::find(names.begin(), names.end(), expected), names.end()) << expected;
  for (const auto& n : names) {
    const auto runs = LoadBuiltinScenario(n);
    ASSERT_FALSE(runs.empty()) << n;
    for (const auto& s : runs) {
      EXPECT_EQ(s.name, n);
      EXPECT_EQ(s.source, "builtin:" + n);
    }
  }
}

TEST(ScenarioYaml, ResolvedYamlRoundTrips) {
  for (const auto& n : BuiltinScenarioNames()) {
    for (const auto& s : LoadBuiltinScenario(n)) {
      const std::string y1 = ScenarioToYaml(s);
      const auto again = LoadScenarioString(y1, "resolved.yaml");
      ASSERT_EQ(again.size(), 1u);
      Scenario s2 = again.front();
      s2.variant = s.variant;
      s2.source = s.source;
      EXPECT_EQ(ScenarioToYaml(s2), y1) << n << "/" << s.variant;
      // Spot checks of values that must survive exactly.
      EXPECT_EQ(s2.duration, s.duration);
      EXPECT_EQ(Cascade(s2).torque.k_S, Cascade(s).torque.k_S);
      EXPECT_EQ(s2.trajectory.position, s.trajectory.position);
      EXPECT_EQ(s2.thresholds.max_position_error.has_value(),
                s.thresholds.max_position_error.has_value());
    }
  }
}

TEST(ScenarioYaml, DefaultsAndOverrides) {
  const auto runs =
      LoadScenarioString("name: a\nduration: 2.5\ncontroller: {tank: {epsilon: 0.2}}\n", "t.yaml");
  ASSERT_EQ(runs.size(), 1u);
  const Scenario& s = runs[0];
  EXPECT_EQ(s.duration, 2.5);
  EXPECT_EQ(Cascade(s).impedance.tank.epsilon, 0.2);
  EXPECT_EQ(Cascade(s).impedance.tank.initial_energy, 2.0);   // interpretation.md#tank default
  EXPECT_EQ(Cascade(s).impedance.gains.stiffness[0], 800.0);  // Table 2
  EXPECT_EQ(s.controller.rate_hz, 4000.0);
  EXPECT_EQ(Cascade(s).model_update_period, 3);
  // The accurate plant step by default (docs/plant.md "Integrator"): multirate, 7 substeps.
  EXPECT_EQ(s.plant.rate_hz, 28000.0);
  EXPECT_EQ(s.plant.options.integrator, PlantIntegrator::kMultirate);

  const auto o = LoadScenarioString(
      "name: a\n", "t.yaml", "",
      {"duration=1.5", "controller.mode=position", "trajectory.position=[0.1, 0, 0]"});
  EXPECT_EQ(o[0].duration, 1.5);
  EXPECT_EQ(Cascade(o[0]).initial_mode, ControlMode::kPosition);
  EXPECT_EQ(o[0].trajectory.position.x(), 0.1);
  // A scalar for a 6-vector sets every component.
  EXPECT_EQ(Cascade(LoadScenarioString("controller: {damping_ratio: 1.0}\n", "t")[0])
                .impedance.gains.damping_ratio,
            Vector6::Constant(1.0));
}

TEST(ScenarioYaml, VariantsAndExtends) {
  const auto runs = LoadScenarioString(
      "extends: point_to_point\nname: mine\nduration: 1.0\n"
      "variants:\n  a: {controller: {law: full}}\n  b: {duration: 2.0}\n",
      "t.yaml");
  ASSERT_EQ(runs.size(), 2u);
  EXPECT_EQ(runs[0].variant, "a");
  EXPECT_EQ(runs[0].name, "mine");
  EXPECT_EQ(Cascade(runs[0]).impedance.law, CartesianLaw::kFloatingBase27);
  EXPECT_EQ(runs[0].duration, 1.0);
  EXPECT_EQ(runs[1].duration, 2.0);
  // Inherited from point_to_point:
  EXPECT_EQ(runs[1].trajectory.kind, TrajectoryKind::kPointToPoint);
  EXPECT_EQ(runs[1].trajectory.position,
            LoadBuiltinScenario("point_to_point")[0].trajectory.position);
}

TEST(ScenarioYaml, UnknownKeysAreErrorsWithFileLineAndPath) {
  std::string e = ErrorOf("name: a\nduraton: 3\n");
  ExpectContains(e, "test.yaml:2:");
  ExpectContains(e, "duraton");
  ExpectContains(e, "unknown key");
  ExpectContains(e, "duration");  // the list of known keys helps with the typo
  e = ErrorOf("controller:\n  tank:\n    epsilom: 0.1\n");
  ExpectContains(e, "test.yaml:3:");
  ExpectContains(e, "controller.tank.epsilom");
  e = ErrorOf("plant:\n  walls:\n    - {anchor: frame_start, stifness: 10}\n");
  ExpectContains(e, "plant.walls[0].stifness");
  e = ErrorOf("variants:\n  v1: {plant: {nope: 1}}\n");
  ExpectContains(e, "variants.v1.plant.nope");
  e = ErrorOf("name: a\n", {"controller.nope=3"});
  ExpectContains(e, "--set controller.nope=3");
  ExpectContains(e, "controller.nope");
}

TEST(ScenarioYaml, WrongTypesAreErrors) {
  ExpectContains(ErrorOf("duration: abc\n"), "duration: expected a number, got 'abc'");
  ExpectContains(ErrorOf("duration: [1, 2]\n"), "duration: expected a number, got a list");
  ExpectContains(ErrorOf("seed: -3\n"), "seed: expected a non-negative integer");
  ExpectContains(ErrorOf("controller: {model_divider: 2.5}\n"),
                 "controller.model_divider: expected an integer");
  ExpectContains(ErrorOf("controller: {friction_observer: maybe}\n"), "expected true or false");
  ExpectContains(ErrorOf("controller: {mode: fast}\n"),
                 "expected one of impedance, position, got 'fast'");
  ExpectContains(ErrorOf("trajectory: {position: [1, 2]}\n"),
                 "trajectory.position: expected a list of 3 numbers, got 2 values");
  ExpectContains(ErrorOf("controller: 5\n"), "controller: expected a map of keys");
  ExpectContains(ErrorOf("controller: {k_t: [1, x]}\n"), "controller.k_t[1]: expected a number");
  ExpectContains(ErrorOf("duration: inf\n"), "duration: must be finite");
  ExpectContains(ErrorOf("duration: 1e999\n"), "duration: expected a number");
  ExpectContains(ErrorOf("- 1\n- 2\n"), "a scenario file must be a map");
  ExpectContains(ErrorOf("name: [unclosed\n"), "YAML syntax error");
}

TEST(ScenarioYaml, ImpossibleValuesAreErrors) {
  ExpectContains(ErrorOf("duration: -1\n"), "duration: must be in (0, 36000] s, got -1");
  ExpectContains(ErrorOf("plant: {rate_hz: 6000}\n"),
                 "plant.rate_hz: must be an integer multiple of controller.rate_hz");
  ExpectContains(ErrorOf("output: {log_rate_hz: 3000}\n"),
                 "output.log_rate_hz: must divide controller.rate_hz");
  ExpectContains(ErrorOf("controller: {model_divider: 0}\n"),
                 "controller.model_divider: must be in [1, 100]");
  ExpectContains(ErrorOf("controller: {tank: {epsilon: 3}}\n"),
                 "controller.tank.initial_energy: must exceed epsilon");
  ExpectContains(ErrorOf("controller: {tank: {delta: 1.5}}\n"),
                 "controller.tank.delta: must be in (0, 1]");
  ExpectContains(ErrorOf("controller: {stiffness: [800, 800, -1, 200, 200, 200]}\n"),
                 "controller.stiffness: component 2 must be > 0");
  ExpectContains(ErrorOf("controller: {k_t: [1, -2]}\n"), "controller.k_t: every K_T must be > -1");
  ExpectContains(ErrorOf("trajectory: {kind: waypoints}\n"),
                 "trajectory.waypoints: kind waypoints needs at least one waypoint");
  ExpectContains(ErrorOf("trajectory: {duration: 0}\n"), "trajectory.duration: must be > 0 s");
  ExpectContains(ErrorOf("trajectory: {rotation: [4, 0, 0]}\n"),
                 "trajectory.rotation: rotation angle must be below pi");
  ExpectContains(ErrorOf("plant: {sensors: {tau: {noise_stddev: -0.1}}}\n"),
                 "plant.sensors.tau.noise_stddev: must be >= 0");
  ExpectContains(ErrorOf("plant: {perturbation: {random_range: 0.95}}\n"),
                 "plant.perturbation.random_range: must be in [0, 0.9)");
  ExpectContains(ErrorOf("plant: {walls: [{normal: [0, 0, 0]}]}\n"),
                 "plant.walls[0].normal: must not be zero");
  ExpectContains(ErrorOf("plant: {wrenches: [{kind: ramp, duration: 0}]}\n"),
                 "plant.wrenches[0].duration: a ramp needs a rise time > 0");
  ExpectContains(ErrorOf("plant: {target: {enabled: true, inertia: 0.5}}\n"),
                 "plant.target.inertia: must be symmetric positive definite");
  ExpectContains(ErrorOf("model: {builtin: hal9000}\n"),
                 "model.builtin: unknown built-in model 'hal9000'");
  ExpectContains(ErrorOf("name: 'a b'\n"), "name: must consist of letters");
  // The line of the offending value is named.
  ExpectContains(ErrorOf("name: x\nduration: -2\n"), "test.yaml:2:");
  ExpectContains(ErrorOf("name: x\n", {"duration=-2"}), "--set duration=-2");
}

TEST(ScenarioYaml, MissingFilesAreErrors) {
  try {
    LoadScenarioFile("/nonexistent/dir/scenario.yaml");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    ExpectContains(e.what(), "/nonexistent/dir/scenario.yaml: scenario file not found");
  }
  ExpectContains(ErrorOf("model: {urdf: nowhere.urdf, yaml: nowhere.yaml}\n"),
                 "model.urdf: file not found: 'nowhere.urdf'");
  ExpectContains(ErrorOf("model: {urdf: nowhere.urdf}\n"),
                 "model.yaml: is required when model.urdf is set");
  ExpectContains(ErrorOf("extends: no_such_builtin\n"), "extends");
  ExpectContains(ErrorOf("extends: ./missing.yaml\n"), "file not found");
  try {
    LoadScenario("no_such_scenario_name");
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    ExpectContains(e.what(), "no built-in scenario of that name");
    ExpectContains(e.what(), "step_response");
  }
}

TEST(ScenarioYaml, FilesResolveRelativePaths) {
  const fs::path dir = fs::temp_directory_path() / "orbitank_scenario_yaml_test";
  fs::create_directories(dir / "sub");
  {
    std::ofstream(dir / "sub" / "base.yaml") << "name: base\nduration: 1.25\n";
    std::ofstream(dir / "main.yaml") << "extends: sub/base.yaml\nseed: 7\n";
  }
  const auto runs = LoadScenarioFile((dir / "main.yaml").string());
  ASSERT_EQ(runs.size(), 1u);
  EXPECT_EQ(runs[0].name, "base");
  EXPECT_EQ(runs[0].duration, 1.25);
  EXPECT_EQ(runs[0].seed, 7u);
  { std::ofstream(dir / "bad.yaml") << "name: bad\n\nplant:\n  rk5: true\n"; }
  try {
    LoadScenarioFile((dir / "bad.yaml").string());
    ADD_FAILURE();
  } catch (const ConfigError& e) {
    ExpectContains(e.what(), (dir / "bad.yaml").string() + ":4:");
    ExpectContains(e.what(), "plant.rk5: unknown key");
  }
  fs::remove_all(dir);
}

TEST(ScenarioYaml, SchemaListsEveryKey) {
  const std::string md = ScenarioSchemaMarkdown();
  for (const char* key :
       {"`duration`", "`controller.tank.epsilon`", "`trajectory.waypoints[].hold`",
        "`plant.target.mass`", "`plant.walls[].stiffness`", "`thresholds.min_passivity_margin`",
        "`plant.perturbation.friction_scale`", "`plant.rate_hz`",
        "`plant.sensors.tau.noise_stddev`"})
    ExpectContains(md, key);
  ExpectContains(md, "| `controller.rate_hz` | number | `4000.0` | Hz |");
}

TEST(ScenarioYaml, DocsKeyTableIsTheGeneratedSchema) {
  // docs/scenarios.md holds the output of `orbitank schema` verbatim: regenerate it with
  // `orbitank schema` when a parameter struct's Visit changes.
  std::ifstream in(std::string(ORBITANK_SOURCE_DIR) + "/docs/scenarios.md");
  ASSERT_TRUE(in.good());
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str(), md = ScenarioSchemaMarkdown();
  const auto at = doc.find("| key | type |");
  ASSERT_NE(at, std::string::npos);
  EXPECT_EQ(doc.substr(at, md.size()), md);
  EXPECT_EQ(doc.substr(at + md.size(), 1), "\n");  // the table ends there
}

}  // namespace
}  // namespace orbitank
