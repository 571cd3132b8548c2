// Proof that dispersions reach the simulation: 200 runs of a campaign, the values the built plant
// and controller used (read back from them, applied_values.hpp) equal the draws, and their
// sample follows the requested distributions. A key that is parsed but never applied fails here.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <map>
#include <regex>

#include "orbitank/campaign/campaign_runner.hpp"
#include "orbitank/scenario/applied_values.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "testing/kolmogorov_smirnov.hpp"

namespace orbitank {
namespace {

namespace fs = std::filesystem;

CampaignSpec Spec() {
  const std::string yaml = R"(
name: applied
base: base.yaml
runs: 200
seed: 99
set:
  duration: 0.0005
  plant.walls: "[{anchor: frame_start, point: [0.0, 0.0, -0.5], normal: [0.0, 0.0, 1.0], stiffness: ${k}}]"
parameters:
  plant.perturbation.link_mass_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.stiffness_scale: {normal: {mean: 1.0, stddev: 0.1, min: 0.8, max: 1.2}}
  plant.perturbation.motor_inertia_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.friction_scale: {log_uniform: [0.5, 2.0]}
  plant.sensors.delay_ticks: {integer: [0, 2]}
  plant.sensors.tau.noise_stddev: {uniform: [0.0, 0.1]}
  controller.tank.epsilon: {log_uniform: [0.05, 0.5]}
  $k: {uniform: [1000.0, 5000.0]}
keep_series: none
)";
  return LoadCampaignSpecString(yaml, "applied.yaml",
                                std::string(ORBITANK_SOURCE_DIR) + "/tests/data/campaign");
}

const std::vector<RunRow>& Rows() {
  static const std::vector<RunRow> rows = [] {
    CampaignOptions o;
    o.out_dir =
        (fs::temp_directory_path() / ("orbitank_applied_test_" + std::to_string(::getpid())))
            .string();
    fs::remove_all(o.out_dir);
    auto out = RunCampaign(Spec(), o).rows;
    fs::remove_all(o.out_dir);
    return out;
  }();
  return rows;
}

/// (drawn, applied) of every run.
std::vector<std::pair<double, double>> Pairs(const std::string& key, const std::string& applied) {
  std::vector<std::pair<double, double>> out;
  for (const auto& r : Rows()) {
    const double v = key.starts_with("$") ? std::stod(r.ParamText(key)) : r.Param(key);
    out.emplace_back(v, r.Applied(applied));
  }
  return out;
}

std::vector<double> Applied(const std::string& name) {
  std::vector<double> x;
  for (const auto& r : Rows()) x.push_back(r.Applied(name));
  return x;
}

const double kKs = 1.63 / std::sqrt(200.0);  // 1 % level

TEST(CampaignApplied, EveryRunCompletedAndReadBackItsDraws) {
  ASSERT_EQ(Rows().size(), 200u);
  for (const auto& r : Rows()) ASSERT_EQ(r.status, "completed") << r.id << ": " << r.message;
  // A varied key's applied value goes by the key's own name (one schema); $k is the walls'.
  const std::vector<std::string> keys = {"plant.perturbation.link_mass_scale",
                                         "plant.perturbation.stiffness_scale",
                                         "plant.perturbation.motor_inertia_scale",
                                         "plant.perturbation.friction_scale",
                                         "plant.sensors.delay_ticks",
                                         "plant.sensors.tau.noise_stddev",
                                         "controller.tank.epsilon"};
  for (const auto& key : keys)
    for (const auto& [drawn, used] : Pairs(key, key))
      ASSERT_NEAR(used, drawn, 1e-12 * std::abs(drawn)) << key;
  for (const auto& [drawn, used] : Pairs("$k", "plant.walls[0].stiffness"))
    ASSERT_NEAR(used, drawn, 1e-12 * std::abs(drawn)) << "$k";
  // What was not varied stays nominal.
  for (const double b : Applied("plant.perturbation.base_mass_scale")) EXPECT_DOUBLE_EQ(b, 1.0);
}

TEST(CampaignApplied, EveryNameIsAKeyOfTheScenarioSchema) {
  const std::string schema = ScenarioSchemaMarkdown();
  for (const auto& name : AppliedValueNames()) {
    // "plant.walls[0].stiffness" is the list's key "plant.walls[].stiffness"; "...wrench[0]" an
    // entry of the key "...wrench".
    std::string key = std::regex_replace(name, std::regex(R"(\[[0-9]+\]\.)"), "[].");
    key = std::regex_replace(key, std::regex(R"(\[[0-9]+\]$)"), "");
    EXPECT_NE(schema.find("| `" + key + "` |"), std::string::npos) << name << " (" << key << ")";
  }
}

TEST(CampaignApplied, TheAppliedValuesFollowTheRequestedDistributions) {
  const auto uniform = [](double a, double b) {
    return [=](double v) { return (v - a) / (b - a); };
  };
  EXPECT_LT(
      testing::KolmogorovSmirnov(Applied("plant.perturbation.link_mass_scale"), uniform(0.8, 1.2)),
      kKs);
  EXPECT_LT(testing::KolmogorovSmirnov(Applied("plant.perturbation.motor_inertia_scale"),
                                       uniform(0.8, 1.2)),
            kKs);
  EXPECT_LT(
      testing::KolmogorovSmirnov(Applied("plant.sensors.tau.noise_stddev"), uniform(0.0, 0.1)),
      kKs);
  EXPECT_LT(
      testing::KolmogorovSmirnov(Applied("plant.walls[0].stiffness"), uniform(1000.0, 5000.0)),
      kKs);
  const auto log_uniform = [](double a, double b) {
    return [=](double v) { return std::log(v / a) / std::log(b / a); };
  };
  EXPECT_LT(testing::KolmogorovSmirnov(Applied("plant.perturbation.friction_scale"),
                                       log_uniform(0.5, 2.0)),
            kKs);
  EXPECT_LT(testing::KolmogorovSmirnov(Applied("controller.tank.epsilon"), log_uniform(0.05, 0.5)),
            kKs);
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double lo = phi(-2.0), hi = phi(2.0);
  EXPECT_LT(
      testing::KolmogorovSmirnov(Applied("plant.perturbation.stiffness_scale"),
                                 [&](double v) { return (phi((v - 1.0) / 0.1) - lo) / (hi - lo); }),
      kKs);
  std::map<double, int> delay;
  for (const double d : Applied("plant.sensors.delay_ticks")) ++delay[d];
  ASSERT_EQ(delay.size(), 3u);
  for (const auto& [d, n] : delay)
    EXPECT_NEAR(n, 200.0 / 3.0, 4.0 * std::sqrt(200.0 * 2.0 / 9.0)) << d;
}

}  // namespace
}  // namespace orbitank
