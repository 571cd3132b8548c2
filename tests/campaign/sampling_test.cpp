// The draws of a campaign: their distributions (moments, Kolmogorov-Smirnov against the exact
// CDF, frequencies), their independence from the other parameters and from the order, the grid.
#include "orbitank/campaign/sampling.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "orbitank/common/error.hpp"
#include "testing/kolmogorov_smirnov.hpp"

namespace orbitank {
namespace {

constexpr int kDraws = 20000;

ParameterSpec Param(const std::string& key, DistributionKind kind, double min = 0.0,
                    double max = 0.0) {
  ParameterSpec p;
  p.key = key;
  p.kind = kind;
  p.min = min;
  p.max = max;
  return p;
}

std::vector<double> Draws(const ParameterSpec& p, std::uint64_t seed = 11) {
  std::vector<double> x;
  for (long i = 0; i < kDraws; ++i) x.push_back(std::stod(DrawValue(p, SubSeed(seed, p.key, i))));
  return x;
}

const double kKs = 1.63 / std::sqrt(double(kDraws));

TEST(Sampling, UniformMatchesItsCdf) {
  ParameterSpec p = Param("a", DistributionKind::kUniform, 0.8, 1.2);
  const auto x = Draws(p);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 0.8);
  EXPECT_LT(*std::max_element(x.begin(), x.end()), 1.2);
  EXPECT_LT(testing::KolmogorovSmirnov(x, [](double v) { return (v - 0.8) / 0.4; }), kKs);
}

TEST(Sampling, TruncatedNormalMatchesItsCdf) {
  ParameterSpec p = Param("b", DistributionKind::kNormal, 0.0, 0.1);
  p.mean = 0.05;
  p.stddev = 0.02;
  const auto x = Draws(p);
  const auto phi = [](double z) { return 0.5 * std::erfc(-z / std::sqrt(2.0)); };
  const double a = phi((0.0 - 0.05) / 0.02), b = phi((0.1 - 0.05) / 0.02);
  EXPECT_GE(*std::min_element(x.begin(), x.end()), 0.0);
  EXPECT_LE(*std::max_element(x.begin(), x.end()), 0.1);
  EXPECT_LT(testing::KolmogorovSmirnov(
                x, [&](double v) { return (phi((v - 0.05) / 0.02) - a) / (b - a); }),
            kKs);
}

TEST(Sampling, LogUniformIsUniformInTheLogarithm) {
  ParameterSpec p = Param("c", DistributionKind::kLogUniform, 0.01, 1.0);
  const auto x = Draws(p);
  EXPECT_LT(testing::KolmogorovSmirnov(
                x, [](double v) { return (std::log(v) - std::log(0.01)) / std::log(100.0); }),
            kKs);
}

TEST(Sampling, IntegerAndChoiceHitEveryValueEqually) {
  ParameterSpec p = Param("d", DistributionKind::kInteger, 0.0, 2.0);
  std::map<std::string, int> count;
  for (long i = 0; i < kDraws; ++i) ++count[DrawValue(p, SubSeed(3, p.key, i))];
  ASSERT_EQ(count.size(), 3u);
  double chi2 = 0.0;
  for (const auto& [v, c] : count) chi2 += std::pow(c - kDraws / 3.0, 2) / (kDraws / 3.0);
  EXPECT_LT(chi2, 9.21);  // chi-square, 2 degrees of freedom, 1 %
  EXPECT_TRUE(count.count("0") && count.count("1") && count.count("2"));

  ParameterSpec q = Param("e", DistributionKind::kChoice);
  q.values = {"impedance", "position"};
  int imp = 0;
  for (long i = 0; i < kDraws; ++i) imp += DrawValue(q, SubSeed(3, q.key, i)) == "impedance";
  EXPECT_NEAR(imp, kDraws / 2.0, 3.0 * std::sqrt(kDraws / 4.0));
}

TEST(Sampling, ParametersAreIndependentAndDrawsAreNotCorrelated) {
  // Two parameters of the same run draw from different sub-seeds: uncorrelated.
  ParameterSpec a =
      Param("plant.perturbation.link_mass_scale", DistributionKind::kUniform, 0.0, 1.0);
  ParameterSpec b =
      Param("plant.perturbation.stiffness_scale", DistributionKind::kUniform, 0.0, 1.0);
  const auto x = Draws(a), y = Draws(b);
  double sxy = 0.0;
  for (int i = 0; i < kDraws; ++i) sxy += (x[i] - 0.5) * (y[i] - 0.5);
  const double corr = sxy / kDraws / (1.0 / 12.0);
  EXPECT_LT(std::abs(corr), 4.0 / std::sqrt(double(kDraws)));
}

CampaignSpec TwoParameterSpec() {
  CampaignSpec s;
  s.base = "point_to_point";
  s.runs = 50;
  s.seed = 5;
  s.parameters = {
      Param("plant.perturbation.link_mass_scale", DistributionKind::kUniform, 0.8, 1.2),
      Param("plant.perturbation.stiffness_scale", DistributionKind::kUniform, 0.8, 1.2)};
  return s;
}

TEST(Sampling, AddingAParameterLeavesTheOthersDrawsAlone) {
  CampaignSpec s = TwoParameterSpec();
  CampaignSpec t = s;
  t.parameters.insert(t.parameters.begin(),
                      Param("plant.sensors.delay_ticks", DistributionKind::kInteger, 0, 2));
  for (long i = 0; i < s.total_runs(); ++i) {
    const RunPlan a = PlanRun(s, i), b = PlanRun(t, i);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.params[0].value, b.params[1].value);
    EXPECT_EQ(a.params[1].value, b.params[2].value);
  }
}

TEST(Sampling, ARunDependsOnlyOnTheSpecAndItsIndex) {
  const CampaignSpec s = TwoParameterSpec();
  const RunPlan late = PlanRun(s, 37);
  for (long i = 0; i < 37; ++i) PlanRun(s, i);
  const RunPlan again = PlanRun(s, 37);
  EXPECT_EQ(late.Overrides(s), again.Overrides(s));
  EXPECT_EQ(late.id, "r000037");
  // Different runs differ, and the value text reads back as the value drawn.
  EXPECT_NE(PlanRun(s, 1).params[0].value, PlanRun(s, 2).params[0].value);
  EXPECT_THROW(PlanRun(s, 50), ConfigError);
}

TEST(Sampling, GridPointsInterleaveAndEachGetsItsRuns) {
  CampaignSpec s = TwoParameterSpec();
  s.runs = 3;
  s.grid = {{"controller.mode", {"impedance", "position"}},
            {"plant.sensors.delay_ticks", {"0", "1", "2"}}};
  ASSERT_EQ(s.total_runs(), 18);
  std::map<std::string, int> count;
  for (long i = 0; i < s.total_runs(); ++i) {
    const RunPlan p = PlanRun(s, i);
    ++count[p.params[0].value + "/" + p.params[1].value];
  }
  EXPECT_EQ(count.size(), 6u);
  for (const auto& [k, c] : count) EXPECT_EQ(c, 3) << k;
  // Every grid point sees the same samples.
  for (long i = 0; i < s.total_runs(); ++i) {
    EXPECT_EQ(PlanRun(s, i).params[2].value, PlanRun(s, i % 6 + 6 * (i / 6)).params[2].value);
    EXPECT_EQ(PlanRun(s, i).params[2].value, PlanRun(s, 6 * (i / 6)).params[2].value);
    EXPECT_EQ(PlanRun(s, i).seed, PlanRun(s, 6 * (i / 6)).seed);
  }
  EXPECT_NE(PlanRun(s, 0).params[2].value, PlanRun(s, 6).params[2].value);
  // The first 6 runs are the 6 grid points, the last axis fastest.
  EXPECT_EQ(PlanRun(s, 0).params[1].value, "0");
  EXPECT_EQ(PlanRun(s, 1).params[1].value, "1");
  EXPECT_EQ(PlanRun(s, 3).params[0].value, "position");
}

TEST(Sampling, VariablesFillTheSetValues) {
  CampaignSpec s;
  s.base = "tank_worth";
  s.sets = {"plant.wrenches=[{kind: step, wrench: [0, ${load}, 0, 0, 0, -${load}]}]"};
  s.parameters = {Param("$load", DistributionKind::kUniform, 10.0, 20.0)};
  const RunPlan p = PlanRun(s, 0);
  const auto o = p.Overrides(s);
  const std::string v = p.params[0].value;
  EXPECT_EQ(o[0], "plant.wrenches=[{kind: step, wrench: [0, " + v + ", 0, 0, 0, -" + v + "]}]");
  for (const auto& text : o) EXPECT_EQ(text.find("$load="), std::string::npos) << text;
  // ${name*k}: the value times k; an unknown variable is an error.
  const std::vector<RunParameter> vars = {{"$load", "2.5"}, {"$f", "3"}};
  EXPECT_EQ(Substitute("[${load*0.5}, ${load*-2}, ${load}, ${load*f}]", vars),
            "[1.25, -5.0, 2.5, 7.5]");
  EXPECT_THROW(Substitute("${lode}", vars), ConfigError);
  EXPECT_THROW(Substitute("${load*x}", vars), ConfigError);
}

}  // namespace
}  // namespace orbitank
