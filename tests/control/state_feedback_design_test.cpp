// Pole placement of the joint position controller on the two-mass joint
// (state_feedback_design.hpp), checked against the eigenvalues of the closed-loop state matrix
// built here from the joint equations (not from the design's polynomials).
#include "orbitank/control/state_feedback_design.hpp"

#include <complex>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;
using Matrix5 = Eigen::Matrix<double, 5, 5>;

// x = [q, q_dot, theta, theta_dot, z]: M q_dd = K (theta - q), B theta_dd = u - tau,
// u = (1 + K_T) tau_d - K_T tau - K_S tau_dot - K_D theta_dot,
// tau_d = -k_p theta - k_d theta_dot + k_i z, z_dot = -q (or -theta).
Eigen::Matrix<std::complex<double>, 5, 1> ClosedLoopPoles(const TwoMassJoint& j,
                                                          const StateFeedbackDesign& d) {
  Matrix5 A = Matrix5::Zero();
  const double g = 1.0 + j.k_T;
  A(0, 1) = 1.0;
  A(1, 0) = -j.K / j.M;
  A(1, 2) = j.K / j.M;
  A(2, 3) = 1.0;
  // B theta_dd = g tau_d - (1 + K_T) tau - K_S tau_dot - K_D theta_dot, tau = K (theta - q)
  A(3, 0) = g * j.K / j.B;
  A(3, 1) = j.k_S * j.K / j.B;
  A(3, 2) = (-g * d.k_p - g * j.K) / j.B;
  A(3, 3) = (-g * d.k_d - j.k_S * j.K - j.k_D) / j.B;
  A(3, 4) = g * d.k_i / j.B;
  A(4, j.integrate_motor ? 2 : 0) = -1.0;
  return Eigen::EigenSolver<Matrix5>(A).eigenvalues();
}

// The caesar_like joints (drives, Table 1 with joint 4 corrected and joint 7's loop off, link
// inertias of the order of the home pose's M_sigma diagonal).
std::vector<TwoMassJoint> Joints() {
  const double M[7] = {3.0, 3.0, 0.8, 0.9, 0.05, 0.06, 0.002};
  const double B[7] = {2.0, 2.0, 1.0, 1.0, 0.4, 0.4, 0.4};
  const double K[7] = {3e4, 3e4, 2e4, 2e4, 1e4, 1e4, 1e4};
  const double kT[7] = {1.590, 4.966, 4.461, 2.495, 2.709, 1.940, 0.0};
  const double kS[7] = {0.0068798, 0.0182072, 0.0083539, 0.016764, 0.0221534, 0.00608, 0.0};
  const double kD[7] = {-2.0, -4.0, -4.5, -2.0, -2.0, 0.0, 0.0};
  std::vector<TwoMassJoint> out;
  for (int i = 0; i < 7; ++i) out.push_back({M[i], B[i], K[i], kT[i], kS[i], kD[i], i == 6});
  return out;
}

TEST(StateFeedbackDesign, PlacesTheDominantCubicAndKeepsTheRestStable) {
  for (double f : {1.0, 2.0, 3.0, 5.0}) {
    const double w = 2.0 * kPi * f, zeta = 0.8;
    const std::complex<double> want[3] = {{-w, 0.0},
                                          {-zeta * w, w * std::sqrt(1 - zeta * zeta)},
                                          {-zeta * w, -w * std::sqrt(1 - zeta * zeta)}};
    for (const TwoMassJoint& j : Joints()) {
      const StateFeedbackDesign d = DesignStateFeedback(j, w, zeta);
      ASSERT_TRUE(d.ok) << f << " Hz: " << d.reason;
      const auto poles = ClosedLoopPoles(j, d);
      for (const auto& p : want) {
        double best = INFINITY;
        for (int i = 0; i < 5; ++i) best = std::min(best, std::abs(poles[i] - p));
        EXPECT_LT(best, 1e-6 * w) << f << " Hz, M " << j.M;
      }
      for (int i = 0; i < 5; ++i) EXPECT_LT(poles[i].real(), 0.0) << f << " Hz, M " << j.M;
      EXPECT_GT(d.residual_damping, 0.0);
      EXPECT_GT(d.k_i, 0.0);
    }
  }
}

TEST(StateFeedbackDesign, StiffJointGivesTheRigidBodyGains) {
  // K -> infinity: (M + B_theta) s^3 + (k_d + K_D / g) s^2 + k_p s + k_i = (M + B_theta)(s + w)^3.
  TwoMassJoint j{2.0, 1.0, 1e10, 1.5, 0.0, -1.0, false};
  const double w = 2.0 * kPi * 2.0, m = j.M + j.B / (1.0 + j.k_T);
  const StateFeedbackDesign d = DesignStateFeedback(j, w, 1.0);
  ASSERT_TRUE(d.ok) << d.reason;
  EXPECT_NEAR(d.k_p, 3.0 * m * w * w, 1e-4 * d.k_p);
  EXPECT_NEAR(d.k_d + j.k_D / (1.0 + j.k_T), 3.0 * m * w, 1e-4 * d.k_d);
  EXPECT_NEAR(d.k_i, m * w * w * w, 1e-4 * d.k_i);
}

TEST(StateFeedbackDesign, RejectsWhatItCannotStabilizeWithTheReason) {
  // A soft joint with a weakly damped torque loop (joint 4 with Table 1's printed K_S) asked
  // for a bandwidth at its elastic mode.
  TwoMassJoint j{0.9, 1.0, 2e3, 2.495, 0.0016764, -2.0, false};
  const StateFeedbackDesign d = DesignStateFeedback(j, 2.0 * kPi * 15.0, 1.0);
  EXPECT_FALSE(d.ok);
  EXPECT_NE(d.reason.find("unstable"), std::string::npos) << d.reason;
  EXPECT_FALSE(DesignStateFeedback(j, -1.0, 1.0).ok);
}

}  // namespace
}  // namespace orbitank
