// Delay margin of the torque loop (11): the analytic margin against an independent time-domain
// simulation of the delayed two-mass joint, and the margins of the robot's joints that chose
// the defaults (joint 4's K_S, joint 7's loop; docs/interpretation.md "Delay").
#include "orbitank/control/torque_loop_margin.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "orbitank/control/joint_torque_controller.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

constexpr double kTick = 1.0 / 4000.0;

// Peak |tau| in the last and the first 20 % of a run of the delayed loop after a torque kick:
// semi-implicit Euler at 0.5 us with a delay line (no shared code with the analysis).
double GrowthRatio(double K, double B, double I, double kT, double kS, double delay) {
  const double h = 0.5e-6;
  const int nd = static_cast<int>(std::lround(delay / h));
  const int steps = static_cast<int>(0.4 / h);
  std::vector<double> tau_line(nd + 1, 0.0), dtau_line(nd + 1, 0.0);
  double th = 1e-4, dth = 0.0, q = 0.0, dq = 0.0;  // a kick: motor displaced
  double early = 0.0, late = 0.0;
  for (int k = 0; k < steps; ++k) {
    const double tau = K * (th - q), dtau = K * (dth - dq);
    tau_line[k % (nd + 1)] = tau;
    dtau_line[k % (nd + 1)] = dtau;
    const int r = (k + 1) % (nd + 1);  // the sample taken nd steps ago
    const double u = -kT * tau_line[r] - kS * dtau_line[r];  // (11) with tau_d = 0
    dth += h * (u - tau) / B;
    th += h * dth;
    if (I > 0.0) {
      dq += h * tau / I;
      q += h * dq;
    }
    if (k < steps / 5) early = std::max(early, std::abs(tau));
    if (k > 4 * steps / 5) late = std::max(late, std::abs(tau));
  }
  return late / early;
}

TEST(TorqueLoopMargin, MatchesTheSimulatedDelayedLoop) {
  struct Case { double K, B, I, kT, kS; };
  // Joint 4 as printed (blocked and with a 0.31 kg m^2 link), joint 7 with link 7 (0.001).
  for (const Case& c : {Case{2e4, 1.0, 0.0, 2.495, 0.0016764},
                        Case{2e4, 1.0, 0.31, 2.495, 0.0016764},
                        Case{1e4, 0.4, 0.00098, 1.521, 0.005303}}) {
    const TorqueLoopMargin m = ComputeTorqueLoopMargin(c.K, c.B, c.I, c.kT, c.kS);
    ASSERT_TRUE(std::isfinite(m.delay_margin));
    EXPECT_LT(GrowthRatio(c.K, c.B, c.I, c.kT, c.kS, 0.85 * m.delay_margin), 1.0) << c.I;
    EXPECT_GT(GrowthRatio(c.K, c.B, c.I, c.kT, c.kS, 1.15 * m.delay_margin), 1.0) << c.I;
  }
}

// Link inertia each joint's elastic mode moves at the home pose: 1 / (M^-1)_jj.
std::vector<double> LinkInertias() {
  const Robot r = LoadBuiltinRobot();
  Data d(r.model);
  const MatrixX Minv = Crba(r.model, d, r.HomeConfiguration()).inverse();
  std::vector<double> I;
  for (int j = 0; j < r.model.njoints; ++j) {
    const int k = r.model.joint_v_offset() + j;
    I.push_back(1.0 / Minv(k, k));
  }
  return I;
}

TEST(TorqueLoopMargin, DefaultsTolerateFourTicksWhereTable1AsPrintedDoesNot) {
  const Robot r = LoadBuiltinRobot();
  const std::vector<double> I = LinkInertias();
  const JointTorqueControllerParams printed = JointTorqueControllerParams::Table1Printed();
  const JointTorqueControllerParams dflt;
  double worst_printed = 1e9, worst_default = 1e9;
  for (int j = 0; j < r.model.njoints; ++j) {
    const JointDrive& dr = r.drives[j];
    for (const double Ij : {0.0, I[j]}) {  // blocked and free link
      const double mp = ComputeTorqueLoopMargin(dr.stiffness, dr.motor_inertia, Ij,
                                                printed.k_T[j], printed.k_S[j]).TicksAt(kTick);
      const double md = ComputeTorqueLoopMargin(dr.stiffness, dr.motor_inertia, Ij, dflt.k_T[j],
                                                dflt.k_S[j]).TicksAt(kTick);
      worst_printed = std::min(worst_printed, mp);
      worst_default = std::min(worst_default, md);
    }
  }
  // Printed: the wrist mode (joint 7, 510 Hz) fails between 1 and 2 ticks, joint 4 near 2.
  EXPECT_LT(worst_printed, 1.5);
  EXPECT_GT(worst_printed, 1.0);
  EXPECT_LT(ComputeTorqueLoopMargin(2e4, 1.0, I[3], 2.495, 0.0016764).TicksAt(kTick), 2.5);
  // Defaults: every loop keeps more than 4 ticks (joints 5/6 at about 4.6 are the limit).
  EXPECT_GT(worst_default, 4.0);
  EXPECT_LT(worst_default, 5.0);
}

TEST(TorqueLoopMargin, JointFourDampingUnderBothReadings) {
  const TorqueLoopMargin printed = ComputeTorqueLoopMargin(2e4, 1.0, 0.0, 2.495, 0.0016764);
  const TorqueLoopMargin fixed = ComputeTorqueLoopMargin(2e4, 1.0, 0.0, 2.495, 0.016764);
  EXPECT_NEAR(printed.zeta, 0.063, 0.002);
  EXPECT_NEAR(fixed.zeta, 0.634, 0.002);
  EXPECT_NEAR(printed.frequency_hz, 42.1, 0.1);
}

}  // namespace
}  // namespace orbitank
