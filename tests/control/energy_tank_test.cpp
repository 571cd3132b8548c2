// Energy tank (32)-(35) on an idealized Cartesian mass with the same time-varying stiffness law
// the controller uses: passivity with the tank, a violation without it, smooth valves.
#include "orbitank/control/energy_tank.hpp"

#include <cmath>
#include <random>
#include <vector>

#include <gtest/gtest.h>

#include "orbitank/common/error.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(EnergyTank, ValvesAreSmoothAndBounded) {
  EnergyTankParams p;
  EnergyTank tank(p);
  // Drain the tank slowly and watch gamma go continuously to 0 at epsilon.
  double prev_gamma = tank.Gamma(0.0, 1e-3);
  EXPECT_DOUBLE_EQ(prev_gamma, 1.0);
  for (int k = 0; k < 200000; ++k) {
    const double g = tank.Gamma(1.0, 1e-4);
    EXPECT_LE(std::abs(g - prev_gamma), 2e-3) << "gamma jump at T = " << tank.energy();
    prev_gamma = g;
    tank.Integrate(0.0, g * 1.0, 1e-4);
    EXPECT_GE(tank.energy(), p.epsilon - 1e-12);
  }
  EXPECT_NEAR(tank.energy(), p.epsilon, 2e-3);
  EXPECT_LT(tank.Gamma(1.0, 1e-4), 0.05);
  // Fill: sigma closes smoothly at T_max.
  EnergyTank t2(p);
  double prev_sigma = t2.Sigma();
  for (int k = 0; k < 200000; ++k) {
    t2.Integrate(10.0, 0.0, 1e-4);
    EXPECT_LE(std::abs(t2.last_sigma() - prev_sigma), 2e-2);
    prev_sigma = t2.last_sigma();
  }
  EXPECT_LE(t2.energy(), p.max_energy + 1e-9);
  EXPECT_GT(t2.energy(), p.max_energy - p.band);
}

TEST(EnergyTank, AnOutflowBeyondTheContentIsReportedAsDeficitNotCreated) {
  EnergyTankParams p;  // T(0) = 2 J
  EnergyTank tank(p);
  tank.Integrate(0.0, 1000.0, 2.5e-3);  // books 2.5 J out of 2 J
  EXPECT_EQ(tank.energy(), 0.0);
  EXPECT_NEAR(tank.deficit(), 0.5, 1e-12);
  tank.Reset();
  EXPECT_EQ(tank.deficit(), 0.0);
}

TEST(EnergyTank, ValveKeepsTheUnstoppableOutflowInReserve) {
  EnergyTankParams p;
  p.initial_energy = 0.5;  // 0.4 J above epsilon, well above the valve band
  EnergyTank tank(p);
  const double dt = 1e-3;
  EXPECT_NEAR(tank.Gamma(200.0, dt), 1.0, 1e-12);          // 0.2 J demand: fits
  EXPECT_NEAR(tank.Gamma(200.0, dt, 300.0), 0.5, 1e-12);   // 0.3 J reserved: half of it fits
  EXPECT_EQ(tank.Gamma(200.0, dt, 500.0), 0.0);            // nothing left
}

TEST(EnergyTank, RejectsInvalidParameters) {
  EnergyTankParams p;
  p.epsilon = 0.0;
  EXPECT_THROW(EnergyTank{p}, ConfigError);
  p = EnergyTankParams();
  p.initial_energy = 0.05;
  EXPECT_THROW(EnergyTank{p}, ConfigError);
  p = EnergyTankParams();
  p.delta = 1.5;
  EXPECT_THROW(EnergyTank{p}, ConfigError);
  p = EnergyTankParams();
  p.max_energy = 1.0;
  EXPECT_THROW(EnergyTank{p}, ConfigError);
}

// Passivity over every interval [t1, t2] (the state at any t1 is a valid initial state):
// margin M(t) = integral_0^t e_d F_ext - (V(t) - V(0)); worst = min_t2 [M(t2) - max_{t1<=t2} M(t1)].
struct RunResult {
  double worst_margin_tank = 1e9;   // with V1 of (38) (tank on)
  double worst_margin_plain = 1e9;  // with the storage (31), tank off
  double min_T = 1e9;
};

// Cartesian mass m e_dd = F_c + F_ext, F_c = -D e_d - K_const e + gamma F_var,
// F_var = -(K(t) - K_const) e, K(t) varying like K_c(q(t)), controller sampled at 4 kHz (force
// held), the mass integrated finely in between. Tank bookkeeping as in
// CartesianImpedanceController: the work of the held forces over the last tick (exact for a held
// force), the sampled-spring leak included.
RunResult RunMass(unsigned seed, bool with_tank, double T0 = 2.0, double delta = 1.0) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  const double m = 20.0, K0 = 800.0, D = 2 * 0.7 * std::sqrt(K0 * m), K_const = 0.5 * K0;
  // Random force profile: a slow ramp to 20..40 N, held, released, plus a small sine, and a
  // slowly varying stiffness (0.05..0.15 Hz, +-60 %).
  const double f1 = (20 + 20 * std::abs(U(rng))) * (U(rng) < 0 ? -1 : 1), f2 = 3 * U(rng);
  const double w2 = 2 * kPi * (0.2 + 1.5 * std::abs(U(rng)));
  const double t_on = 0.2 + 0.3 * std::abs(U(rng)), t_off = t_on + 3.0 + 2.0 * std::abs(U(rng));
  const double wk = 2 * kPi * (0.05 + 0.1 * std::abs(U(rng))), phk = kPi * U(rng);
  EnergyTankParams tp;
  tp.enabled = with_tank;
  tp.initial_energy = T0;
  tp.delta = delta;
  EnergyTank tank(tp);
  double e = 0.0, ed = 0.0, work = 0.0;
  const double T = 2.5e-4;
  auto Kt = [&](double t) { return K0 * (1.0 + 0.6 * std::sin(wk * t + phk)); };
  auto Fext = [&](double t) {
    const double ramp = std::min(1.0, std::max(0.0, (t - t_on) / 0.8));
    const double x = 0.5 * (1.0 - std::cos(kPi * ramp));
    return (t < t_off ? f1 * x : 0.0) + f2 * std::sin(w2 * t);
  };
  const double V1_0 = 0.5 * m * ed * ed + 0.5 * K_const * e * e + tank.energy();
  const double V31_0 = 0.5 * m * ed * ed + 0.5 * Kt(0) * e * e;
  RunResult r;
  double max_M1 = 0.0, max_M31 = 0.0;
  double e_prev = e, F_damp_prev = 0.0, F_var_prev = 0.0, F_const_prev = 0.0;
  for (int k = 0; k < 28000; ++k) {
    const double t = k * T;
    if (k > 0) {
      const double de = e - e_prev;
      const double p_diss = -F_damp_prev * de / T;
      const double p_out = ((F_var_prev + F_const_prev) * de + 0.5 * K_const * (e * e - e_prev * e_prev)) / T;
      tank.Integrate(p_diss, p_out, T);
      // Margins at the sample instant, with the last tick booked in the tank.
      const double V1 = 0.5 * m * ed * ed + 0.5 * K_const * e * e + tank.energy();
      const double V31 = 0.5 * m * ed * ed + 0.5 * Kt(t) * e * e;
      const double M1 = work - (V1 - V1_0), M31 = work - (V31 - V31_0);
      max_M1 = std::max(max_M1, M1);
      max_M31 = std::max(max_M31, M31);
      r.worst_margin_tank = std::min(r.worst_margin_tank, M1 - max_M1);
      r.worst_margin_plain = std::min(r.worst_margin_plain, M31 - max_M31);
    }
    const double F_var = -(Kt(t) - K_const) * e;
    const double gamma = tank.Gamma(ed * F_var, T);
    F_damp_prev = -D * ed;
    F_const_prev = -K_const * e;
    F_var_prev = gamma * F_var;
    e_prev = e;
    const double Fc = F_damp_prev + F_const_prev + F_var_prev;
    const int sub = 50;
    const double h = T / sub;
    for (int i = 0; i < sub; ++i) {  // midpoint rule, F_ext continuous
      const double ts = t + i * h;
      const double ed_mid = ed + 0.5 * h * (Fc + Fext(ts)) / m;
      work += h * ed_mid * Fext(ts + 0.5 * h);
      e += h * ed_mid;
      ed += h * (Fc + Fext(ts + 0.5 * h)) / m;
    }
    r.min_T = std::min(r.min_T, tank.energy());
  }
  return r;
}

TEST(EnergyTank, PassiveWithTankOverSeededRandomForceProfiles) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const RunResult r = RunMass(seed, true);
    // Exact bookkeeping of the held forces: only the plant integration error remains.
    EXPECT_GE(r.worst_margin_tank, -1e-6) << "seed " << seed;
    EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-9) << "seed " << seed;
  }
}

TEST(EnergyTank, PassiveAndAboveEpsilonWhenTheTankRunsDry) {
  // A small initial energy (0.15 J) and delta = 0.02: the variable stiffness must switch off smoothly.
  int depleted = 0;
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const RunResult r = RunMass(seed, true, 0.15, 0.02);
    EXPECT_GE(r.worst_margin_tank, -1e-6) << "seed " << seed;
    EXPECT_GE(r.min_T, EnergyTankParams().epsilon - 1e-6) << "seed " << seed;
    if (r.min_T < 0.11) ++depleted;
  }
  EXPECT_GT(depleted, 0);  // the profiles do reach the lower bound
}

TEST(EnergyTank, WithoutTankTheSameVaryingStiffnessViolatesPassivity) {
  double worst = 1e9;
  for (unsigned seed = 1; seed <= 8; ++seed) worst = std::min(worst, RunMass(seed, false).worst_margin_plain);
  EXPECT_LT(worst, -0.1);  // a clear violation (> 50x the tolerance above)
}

}  // namespace
}  // namespace orbitank
