// Friction observer (docs/interpretation.md#friction-observer): the estimate follows a friction
// step through its designed filter.
#include "orbitank/control/friction_observer.hpp"

#include <cmath>

#include <gtest/gtest.h>

#include "orbitank/common/error.hpp"

namespace orbitank {
namespace {

// Motor B theta_dd = u_c + tau_f_hat - tau - tau_f with a friction step at t0; observer at 4 kHz,
// plant with fine exact sub-steps (u held). Returns the max deviation of tau_f_hat from the
// analytic filter response y(t) (relative to the step height) after the step.
double MaxDeviationFromFilter(FrictionObserverParams::Kind kind, double* final_value) {
  const double B = 1.0, tf_step = 6.0, t0 = 0.01, T = 2.5e-4;
  VectorX Bv = VectorX::Constant(1, B), maxv = VectorX::Constant(1, 100.0);
  FrictionObserverParams p;
  p.kind = kind;
  FrictionObserver obs(Bv, maxv, p);
  double theta = 0.0, dtheta = 0.0;
  VectorX th(1), dth(1), tau(1), uc(1);
  th.setZero();
  dth.setZero();
  obs.Reset(th, dth);
  const double w = p.omega_o();
  double max_dev = 0.0;
  for (int k = 0; k < 800; ++k) {
    const double t = k * T;
    th[0] = theta;
    dth[0] = dtheta;
    tau[0] = 50.0 * std::sin(2.0 * t);          // some link torque (measured)
    uc[0] = 20.0 * std::cos(3.0 * t) + tau[0];  // some control command
    const double est = obs.Estimate(th, dth)[0];
    if (t > t0) {
      const double s = t - t0;
      // Analytic response of the designed filter to a step arriving at t0. The sampled observer
      // sees the step with up to one tick of delay, so compare with the response delayed by the
      // fraction of a tick since t0 is not on the grid: t0 is chosen on the grid here.
      double y;
      if (kind == FrictionObserverParams::Kind::kPIType) {
        y = 1.0 - std::exp(-w * s) * (1.0 - w * s);  // (2 w s + w^2)/(s + w)^2, zeta = 1
      } else {
        y = 1.0 - std::exp(-w * s);  // L/(s + L)
      }
      max_dev = std::max(max_dev, std::abs(est / tf_step - y));
    }
    const double friction = t >= t0 - 1e-12 ? tf_step : 0.0;
    const double u = uc[0] + est;
    const int sub = 20;
    const double h = T / sub;
    for (int i = 0; i < sub; ++i) {
      const double acc = (u - tau[0] - friction) / B;
      theta += h * dtheta + 0.5 * h * h * acc;
      dtheta += h * acc;
    }
    obs.Propagate(uc, tau, T);
  }
  *final_value = obs.estimate()[0];
  return max_dev;
}

TEST(FrictionObserver, PiTypeFollowsFrictionStepWithDesignedFilter) {
  double final_value = 0.0;
  const double dev = MaxDeviationFromFilter(FrictionObserverParams::Kind::kPIType, &final_value);
  // One 4 kHz sample of delay against omega_o = 157 rad/s: deviation <= omega_o T ~ 4 %.
  EXPECT_LT(dev, 0.05);
  EXPECT_NEAR(final_value, 6.0, 1e-3);
}

TEST(FrictionObserver, PTypeFollowsFrictionStepWithFirstOrderFilter) {
  double final_value = 0.0;
  const double dev = MaxDeviationFromFilter(FrictionObserverParams::Kind::kPType, &final_value);
  EXPECT_LT(dev, 0.05);
  EXPECT_NEAR(final_value, 6.0, 1e-3);
}

TEST(FrictionObserver, PiGainsFromBandwidth) {
  VectorX B = VectorX::Ones(2), m = VectorX::Ones(2);
  FrictionObserverParams p;
  FrictionObserver obs(B, m, p);
  EXPECT_NEAR(obs.L_v(), 2.0 * p.omega_o(), 1e-12);
  EXPECT_NEAR(obs.L_p(), p.omega_o() * p.omega_o(), 1e-9);
}

TEST(FrictionObserver, EstimateIsSaturatedAndZeroWhenDisabled) {
  VectorX B = VectorX::Ones(1), m = VectorX::Constant(1, 2.0);
  FrictionObserverParams p;
  FrictionObserver obs(B, m, p);
  VectorX th = VectorX::Zero(1), dth = VectorX::Zero(1);
  obs.Reset(th, dth);
  dth[0] = -10.0;  // huge mismatch
  EXPECT_DOUBLE_EQ(obs.Estimate(th, dth)[0], 2.0);
  p.enabled = false;
  FrictionObserver off(B, m, p);
  off.Reset(th, VectorX::Zero(1));
  EXPECT_DOUBLE_EQ(off.Estimate(th, dth)[0], 0.0);
}

// A motor with stick/slip friction (stiction 12.5 Nm, Coulomb 10 Nm), at rest, and a controller
// that asks 0.5 Nm of it (a small residual position error). The old observer integrated that
// effort (the stuck motor does not follow the nominal one) up to the breakaway level, and the
// motor crept on. Now the estimate stays 0, the motor stays where it is and |u - tau| is the
// controller's 0.5 Nm.
struct StandstillRun {
  double max_abs_est_stuck = 0.0, final_est = 0.0, final_u_minus_tau = 0.0, creep = 0.0;
};
StandstillRun RunStandstill(FrictionObserverParams::Kind kind) {
  const double B = 2.0, stiction = 12.5, coulomb = 10.0, T = 2.5e-4;
  FrictionObserverParams p;
  p.kind = kind;
  FrictionObserver obs(VectorX::Constant(1, B), VectorX::Constant(1, 1.2 * stiction), p);
  double theta = 0.0, dtheta = 0.0, theta_stop = 0.0;
  bool stuck = true;
  VectorX th = VectorX::Zero(1), dth = VectorX::Zero(1), tau = VectorX::Zero(1), uc(1);
  obs.Reset(th, dth);
  StandstillRun r;
  for (int k = 0; k < 4 * 4000; ++k) {
    th[0] = theta;
    dth[0] = dtheta;
    uc[0] = 0.5;  // effort u_c - tau (tau = 0)
    const double est = obs.Estimate(th, dth)[0];
    const double u = uc[0] + est;
    // Stick/slip: stuck while |u| <= stiction, else Coulomb friction against the motion.
    if (stuck && std::abs(u) > stiction) stuck = false;
    if (!stuck) {
      const double dir = dtheta != 0.0 ? (dtheta > 0.0 ? 1.0 : -1.0) : (u > 0.0 ? 1.0 : -1.0);
      const double v_new = dtheta + T * (u - coulomb * dir) / B;
      if (v_new * dir <= 0.0) {  // rate reversal: sticks
        theta += 0.5 * T * dtheta;
        dtheta = 0.0;
        stuck = true;
      } else {
        theta += 0.5 * T * (dtheta + v_new);
        dtheta = v_new;
      }
    }
    {
      r.max_abs_est_stuck = std::max(r.max_abs_est_stuck, std::abs(est));
      r.creep = std::abs(theta - theta_stop);
    }
    r.final_est = est;
    r.final_u_minus_tau = u;
    obs.Propagate(uc, tau, T);
  }
  return r;
}

TEST(FrictionObserver, BoundedAtStandstillNoWindupToStiction) {
  for (auto kind : {FrictionObserverParams::Kind::kPType, FrictionObserverParams::Kind::kPIType}) {
    const StandstillRun r = RunStandstill(kind);
    EXPECT_LT(r.max_abs_est_stuck, 1e-9);  // no ramp towards breakaway
    EXPECT_EQ(r.creep, 0.0);               // so the motor does not creep
    EXPECT_LT(std::abs(r.final_est), 1e-9);
    EXPECT_NEAR(r.final_u_minus_tau, 0.5, 0.1);  // |u - tau| is the controller's effort
  }
}

// The hold per joint (the cascade holds only the joints whose reference is at rest): two stuck
// motors asked the same 0.5 Nm, joint 1 held, joint 2 not. Joint 1's estimate stays 0; joint 2's
// integrates the effort (the ramp towards breakaway a moving reference needs). With one flag for
// all joints, a joint the path moves could not keep its observer while another is held.
TEST(FrictionObserver, StandstillHoldPerJoint) {
  FrictionObserverParams p;
  FrictionObserver obs(VectorX::Constant(2, 2.0), VectorX::Constant(2, 15.0), p);
  const VectorX th = VectorX::Zero(2), dth = VectorX::Zero(2), tau = VectorX::Zero(2);
  const VectorX uc = VectorX::Constant(2, 0.5);
  obs.Reset(th, dth);
  Eigen::Array<bool, Eigen::Dynamic, 1> hold(2);
  hold << true, false;
  obs.SetStandstillHold(hold);
  for (int k = 0; k < 2000; ++k) {  // 0.5 s at 4 kHz
    obs.Estimate(th, dth);
    obs.Propagate(uc, tau, 2.5e-4);
  }
  const VectorX& est = obs.Estimate(th, dth);
  EXPECT_LT(std::abs(est[0]), 1e-9);
  EXPECT_GT(std::abs(est[1]), 5.0);
  EXPECT_TRUE(obs.still()[0]);
  EXPECT_FALSE(obs.still()[1]);
}

TEST(FrictionObserver, RejectsBadParameters) {
  VectorX B = VectorX::Ones(2), m = VectorX::Ones(2);
  FrictionObserverParams p;
  p.frequency_hz = 0.0;
  EXPECT_THROW(FrictionObserver(B, m, p), ConfigError);
  p = FrictionObserverParams();
  p.motor_inertia = VectorX::Constant(2, -1.0);
  EXPECT_THROW(FrictionObserver(B, m, p), ConfigError);
  p = FrictionObserverParams();
  p.max_estimate = VectorX::Ones(3);
  EXPECT_THROW(FrictionObserver(B, m, p), ConfigError);
  p = FrictionObserverParams();
  p.leak_time = 0.0;
  EXPECT_THROW(FrictionObserver(B, m, p), ConfigError);
  p = FrictionObserverParams();
  p.standstill_velocity = -1.0;
  EXPECT_THROW(FrictionObserver(B, m, p), ConfigError);
}

}  // namespace
}  // namespace orbitank
