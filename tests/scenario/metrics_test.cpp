// Metrics against analytic references: a zeta = 0.7 second-order step response (overshoot
// exp(-pi zeta/sqrt(1-zeta^2))), an energy-conserving mass-spring (passivity margin 0) and one
// with injected energy (margin = minus the injection), RMS of known signals, threshold checks.
#include <gtest/gtest.h>

#include <cmath>

#include "orbitank/scenario/metrics.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

TEST(Metrics, SecondOrderStepResponse) {
  const double zeta = 0.7, wn = 5.0, wd = wn * std::sqrt(1 - zeta * zeta), t_step = 0.5;
  StepInfo step{true, t_step, Vector3(1, 2, 3), Vector3(1.05, 2, 3)};
  MetricsConfig cfg;
  MetricsAccumulator acc(cfg, step);
  VectorX u = VectorX::Zero(7);
  MetricSample s;
  s.u = &u;
  const double dt = 1e-4;
  double last_out = 0.0;
  for (int k = 0; k <= 60000; ++k) {
    const double t = k * dt, tt = t - t_step;
    double y = 0.0;
    if (tt >= 0)
      y = 1 - std::exp(-zeta * wn * tt) *
                  (std::cos(wd * tt) + zeta / std::sqrt(1 - zeta * zeta) * std::sin(wd * tt));
    if (tt >= 0 && std::abs(y - 1) > 0.02) last_out = tt;
    s.t = t;
    s.p_des = tt >= 0 ? step.p_to : step.p_from;
    s.p = step.p_from + y * (step.p_to - step.p_from);
    acc.Add(s);
  }
  const Metrics m = acc.Result();
  EXPECT_NEAR(m.overshoot, std::exp(-M_PI * zeta / std::sqrt(1 - zeta * zeta)), 1e-6);  // 4.6 %
  EXPECT_NEAR(m.settling_time, last_out, 1.5 * dt);
  EXPECT_NEAR(m.settling_time, 4.0 / (zeta * wn), 0.35);  // the textbook estimate
  EXPECT_NEAR(m.max_position_error, 0.05, 1e-12);
  EXPECT_GT(m.rise_time, 0.0);
}

TEST(Metrics, PassivityMarginOfAMassSpring) {
  // m x'' = -k x + F_ext: storage V = 1/2 m v^2 + 1/2 k x^2, port v F: margin stays ~0.
  const double mass = 2.0, k = 50.0, dt = 1e-4;
  for (double inject : {0.0, 0.3}) {
    MetricsAccumulator acc(MetricsConfig{}, StepInfo{});
    double x = 0.01, v = 0.0;
    MetricSample s;
    for (int i = 0; i <= 50000; ++i) {
      const double t = i * dt;
      const double F = 2.0 * std::sin(3.0 * t);
      s.t = t;
      s.storage =
          0.5 * mass * v * v + 0.5 * k * x * x + (t > 2.0 ? inject : 0.0);  // inject at t = 2
      s.port_power = v * F;
      acc.Add(s);
      // Symplectic Euler is not exactly energy-consistent: use small steps, tolerance below.
      v += dt * (-k * x + F) / mass;
      x += dt * v;
    }
    const Metrics m = acc.Result();
    EXPECT_NEAR(m.passivity_margin, -inject, 2e-3) << inject;
  }
}

TEST(Metrics, ReferenceJumpIsNotCountedAsEnergyInput) {
  MetricsAccumulator acc(MetricsConfig{}, StepInfo{});
  MetricSample s;
  s.storage = 1.0;
  acc.Add(s);
  s.t = 0.1;
  s.storage = 3.0;  // a step of x_d loads the spring
  s.reference_jump = true;
  acc.Add(s);
  s.t = 0.2;
  s.storage = 2.5;  // then it relaxes
  s.reference_jump = false;
  acc.Add(s);
  EXPECT_NEAR(acc.Result().passivity_margin, 0.0, 1e-15);
  EXPECT_NEAR(acc.current_margin(), 0.5, 1e-15);
}

TEST(Metrics, ErrorsTorquesBaseAndChecks) {
  MetricsConfig cfg;
  cfg.error_from = 1.0;
  MetricsAccumulator acc(cfg, StepInfo{});
  VectorX u = VectorX::Zero(3), tau = VectorX::Zero(3);
  MetricSample s;
  s.u = &u;
  s.tau = &tau;
  s.has_tank = true;
  const int N = 2000;
  for (int i = 0; i < N; ++i) {
    s.t = 2.0 * i / N;
    const double e =
        s.t < 1.0 ? 1.0 : 0.003 * std::sin(2 * M_PI * 5 * s.t);  // first second ignored
    s.p = Vector3(e, 0, 0);
    s.q = Quaternion(Eigen::AngleAxisd(s.t < 1.0 ? 1.0 : 0.01, Vector3::UnitZ()));
    u << std::sin(s.t), -3.0 * s.t, 0.0;
    tau << 0, 0, 5.0 * s.t;
    s.tank_energy = 2.0 - s.t;
    s.q_base = Quaternion(Eigen::AngleAxisd(0.02 * s.t, Vector3::UnitX()));
    s.compute_time = 1e-5;
    acc.Add(s);
  }
  const Metrics m = acc.Result();
  EXPECT_NEAR(m.max_position_error, 0.003, 1e-5);
  EXPECT_NEAR(m.rms_position_error, 0.003 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(m.max_orientation_error, 0.01, 1e-12);
  EXPECT_NEAR(m.max_motor_torque, 3.0 * 2.0 * (N - 1) / N, 1e-9);
  EXPECT_NEAR(m.max_link_torque, 5.0 * 2.0 * (N - 1) / N, 1e-9);
  EXPECT_NEAR(m.max_torque_jump, 3.0 * 2.0 / N, 1e-9);
  EXPECT_NEAR(m.min_tank_energy, 2.0 - 2.0 * (N - 1) / N, 1e-12);
  EXPECT_NEAR(m.base_attitude_drift, 0.02 * 2.0 * (N - 1) / N, 1e-9);
  EXPECT_NEAR(m.compute_time_mean, 1e-5, 1e-15);
  EXPECT_TRUE(std::isnan(m.overshoot));

  ThresholdConfig th;
  th.max_position_error = 0.004;
  th.min_tank_energy = 0.5;
  th.max_overshoot = 0.1;  // NaN (no step) fails: a check on a metric that does not exist
  const auto checks = EvaluateThresholds(th, m);
  ASSERT_EQ(checks.size(), 3u);
  EXPECT_TRUE(checks[0].pass);
  EXPECT_EQ(checks[0].metric, "max_position_error");
  EXPECT_FALSE(checks[1].pass);
  EXPECT_FALSE(checks[2].pass);
}

TEST(Metrics, AddAllocatesNothing) {
  MetricsAccumulator acc(MetricsConfig{}, StepInfo{true, 0.0, Vector3::Zero(), Vector3::UnitX()});
  VectorX u = VectorX::Ones(7);
  MetricSample s;
  s.u = &u;
  s.tau = &u;
  acc.Add(s);  // the first sample sizes the torque buffer
  testing::AllocationCounter counter;
  for (int i = 1; i < 1000; ++i) {
    s.t = i * 1e-3;
    acc.Add(s);
  }
  EXPECT_EQ(counter.count(), 0u);
}

}  // namespace
}  // namespace orbitank

namespace orbitank {
namespace {

// The torque ripple metric: RMS of tau high-passed above 20 Hz, worst joint. A 55 Hz ripple of
// amplitude 0.5 on a slow 2 Hz motion torque of 10 Nm: RMS 0.5/sqrt(2) (the 2nd-order
// high-pass passes 55 Hz at |H| = 1/sqrt(1 + (20/55)^4) = 0.991, takes the 2 Hz motion down to
// (2/20)^2 = 1 %, i.e. 0.07 Nm RMS of 10 Nm).
double Ripple(double ripple_amplitude) {
  MetricsAccumulator acc(MetricsConfig{}, StepInfo{});
  MetricSample s;
  VectorX u = VectorX::Zero(2), tau = VectorX::Zero(2);
  s.u = &u;
  s.tau = &tau;
  for (int i = 0; i <= 4000 * 4; ++i) {
    s.t = i / 4000.0;
    tau << 10.0 * std::sin(2 * M_PI * 2 * s.t), ripple_amplitude * std::sin(2 * M_PI * 55 * s.t);
    acc.Add(s);
  }
  return acc.Result().max_torque_ripple;
}

TEST(Metrics, TorqueRippleIsTheHighPassedRms) {
  EXPECT_NEAR(Ripple(0.5), 0.991 * 0.5 / std::sqrt(2.0), 0.01);
  const double motion_only = Ripple(0.0);
  EXPECT_GT(motion_only, 0.05);  // leakage of the 2 Hz motion: about 1 % of 7.07 Nm
  EXPECT_LT(motion_only, 0.1);
}

}  // namespace
}  // namespace orbitank
