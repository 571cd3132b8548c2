// Blocked-link torque loop (11) against the analytic design of docs/interpretation.md#table-1.
#include "orbitank/control/joint_torque_controller.hpp"

#include <cmath>
#include <complex>
#include <vector>

#include <gtest/gtest.h>
#include <Eigen/Dense>

#include "orbitank/common/error.hpp"
#include "orbitank/control/joint_position_controller.hpp"

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;
// Drive estimates of docs/interpretation.md#robot (B [kg m^2], K [Nm/rad]).
const double kB[7] = {2.0, 2.0, 1.0, 1.0, 0.4, 0.4, 0.4};
const double kK[7] = {3e4, 3e4, 2e4, 2e4, 1e4, 1e4, 1e4};
// Section 3.4 table: f_c [Hz] and zeta (incl. K_D / K), as printed (rounded).
const double kTableFc[7] = {31.4, 47.6, 52.6, 42.1, 48.5, 43.1, 40.0};
const double kTableZeta[7] = {0.26, 0.45, 0.25, 0.06, 0.90, 0.28, 0.26};

struct Identified {
  double omega = 0.0;
  double zeta = 0.0;
};

// Closed-loop (omega, zeta) from a sampled step response y_k (k = 0..), steady value y_ss:
// the deviation of a 2nd-order discrete system obeys d_{k+2} = a1 d_{k+1} + a2 d_k exactly,
// a least-squares fit gives the poles z, and s = ln(z) / T.
Identified IdentifyFromSamples(const std::vector<double>& y, double y_ss, double T) {
  const int N = static_cast<int>(y.size()) - 2;
  Eigen::MatrixXd A(N, 2);
  Eigen::VectorXd b(N);
  for (int k = 0; k < N; ++k) {
    A(k, 0) = y[k + 1] - y_ss;
    A(k, 1) = y[k] - y_ss;
    b[k] = y[k + 2] - y_ss;
  }
  const Eigen::Vector2d a = A.colPivHouseholderQr().solve(b);
  // z^2 - a1 z - a2 = 0
  const std::complex<double> disc = std::sqrt(std::complex<double>(a[0] * a[0] + 4.0 * a[1], 0.0));
  const std::complex<double> z = 0.5 * (a[0] + disc);
  const std::complex<double> s = std::log(z) / T;
  Identified id;
  id.omega = std::abs(s);
  id.zeta = -s.real() / std::abs(s);
  return id;
}

// Exact discrete prediction: motor B theta_dd = u - K theta (link blocked at q = 0), u held over T,
// u = (11) - K_D theta_dot with tau = K theta, tau_dot = K theta_dot sampled.
Identified PredictDiscrete(double B, double K, double kT, double kS, double kD, double T) {
  Eigen::Matrix2d Ac;
  Ac << 0, 1, -K / B, 0;
  Eigen::Matrix<double, 3, 3> Aug = Eigen::Matrix<double, 3, 3>::Zero();
  Aug.topLeftCorner<2, 2>() = Ac * T;
  Aug(1, 2) = T / B;
  // exp of the augmented matrix by scaling and squaring of a Taylor series
  Eigen::Matrix<double, 3, 3> E = Eigen::Matrix<double, 3, 3>::Identity(), term = E;
  const Eigen::Matrix<double, 3, 3> X = Aug / 1024.0;
  for (int i = 1; i < 20; ++i) {
    term = term * X / i;
    E += term;
  }
  for (int i = 0; i < 10; ++i) E = E * E;
  const Eigen::Matrix2d Phi = E.topLeftCorner<2, 2>();
  const Eigen::Vector2d Gam = E.topRightCorner<2, 1>();
  Eigen::RowVector2d Kfb;
  Kfb << kT * K, kS * K + kD;
  const Eigen::Matrix2d Pcl = Phi - Gam * Kfb;
  Eigen::EigenSolver<Eigen::Matrix2d> es(Pcl);
  const std::complex<double> z = es.eigenvalues()[0];
  const std::complex<double> s = std::log(z) / T;
  return {std::abs(s), -s.real() / std::abs(s)};
}

// Simulates the blocked-link step with the controller at rate 1/T, plant RK4 with fine substeps.
std::vector<double> SimulateBlockedLink(int j, const JointTorqueControllerParams& p, double kD,
                                        double T, double t_end, double tau_d_step) {
  JointTorqueController ctrl(7, p);
  double theta = 0.0, dtheta = 0.0;
  const double B = kB[j], K = kK[j];
  VectorX tau = VectorX::Zero(7), dtau = VectorX::Zero(7), tau_d = VectorX::Zero(7),
          tf = VectorX::Zero(7), u = VectorX::Zero(7);
  tau_d[j] = tau_d_step;
  ctrl.Reset(tau);
  std::vector<double> y;
  const int steps = static_cast<int>(t_end / T);
  const int sub = 40;
  const double h = T / sub;
  for (int k = 0; k < steps; ++k) {
    tau[j] = K * theta;
    dtau[j] = K * dtheta;
    y.push_back(tau[j]);
    ctrl.UpdateTorqueRate(tau, dtau, T);
    ctrl.Compute(tau_d, tau, tf, u);
    const double uj = u[j] - kD * dtheta;  // + the position mode's -K_D theta_dot
    auto f = [&](double th, double w, double* dth, double* dw) {
      *dth = w;
      *dw = (uj - K * th) / B;
    };
    for (int i = 0; i < sub; ++i) {
      double k1a, k1b, k2a, k2b, k3a, k3b, k4a, k4b;
      f(theta, dtheta, &k1a, &k1b);
      f(theta + 0.5 * h * k1a, dtheta + 0.5 * h * k1b, &k2a, &k2b);
      f(theta + 0.5 * h * k2a, dtheta + 0.5 * h * k2b, &k3a, &k3b);
      f(theta + h * k3a, dtheta + h * k3b, &k4a, &k4b);
      theta += h / 6.0 * (k1a + 2 * k2a + 2 * k3a + k4a);
      dtheta += h / 6.0 * (k1b + 2 * k2b + 2 * k3b + k4b);
    }
  }
  return y;
}

TEST(JointTorqueController, AnalyticFormulaReproducesTheTableOfSection34) {
  const JointTorqueControllerParams p = JointTorqueControllerParams::Table1Printed();
  JointPositionControllerParams pos;
  JointTorqueController ctrl(7, p);
  for (int j = 0; j < 7; ++j) {
    const double fc = ctrl.BlockedLinkFrequency(j, kK[j], kB[j]) / (2 * kPi);
    const double zeta = ctrl.BlockedLinkDamping(j, kK[j], kB[j], pos.k_D[j]);
    EXPECT_NEAR(fc, kTableFc[j], 0.051) << "joint " << j + 1;
    EXPECT_NEAR(zeta, kTableZeta[j], 0.0051) << "joint " << j + 1;
  }
}

TEST(JointTorqueController, BlockedLinkStepMatchesTableWithinFivePercent) {
  // Near-continuous controller (40 kHz): the realized loop is the designed one.
  const JointTorqueControllerParams p = JointTorqueControllerParams::Table1Printed();
  JointPositionControllerParams pos;
  const double T = 1.0 / 40000.0;
  for (int j = 0; j < 7; ++j) {
    const std::vector<double> y = SimulateBlockedLink(j, p, pos.k_D[j], T, 0.6, 10.0);
    const Identified id = IdentifyFromSamples(y, 10.0, T);
    JointTorqueController c(7, p);
    const double w_design = c.BlockedLinkFrequency(j, kK[j], kB[j]);
    const double z_design = c.BlockedLinkDamping(j, kK[j], kB[j], pos.k_D[j]);
    EXPECT_NEAR(id.omega / (2 * kPi), kTableFc[j], 0.05 * kTableFc[j]) << "joint " << j + 1;
    EXPECT_NEAR(id.zeta, kTableZeta[j], 0.05 * kTableZeta[j]) << "joint " << j + 1;
    EXPECT_NEAR(id.omega, w_design, 0.05 * w_design) << "joint " << j + 1;
    EXPECT_NEAR(id.zeta, z_design, 0.05 * z_design) << "joint " << j + 1;
    // Steady state: tau -> tau_d (integral-free loop with the feed-forward tau_d of (11)).
    EXPECT_NEAR(y.back(), 10.0, 1e-3);
  }
}

TEST(JointTorqueController, At4kHzTheLoopMatchesTheExactDiscretePrediction) {
  // At the paper's 4 kHz the zero-order hold shifts the poles; the realized loop must be the
  // exact discretization of (11) with the motor (independent matrix-exponential model).
  const JointTorqueControllerParams p = JointTorqueControllerParams::Table1Printed();
  JointPositionControllerParams pos;
  const double T = 1.0 / 4000.0;
  for (int j = 0; j < 7; ++j) {
    const std::vector<double> y = SimulateBlockedLink(j, p, pos.k_D[j], T, 0.15, 10.0);
    const Identified id = IdentifyFromSamples(y, 10.0, T);
    const Identified pr = PredictDiscrete(kB[j], kK[j], p.k_T[j], p.k_S[j], pos.k_D[j], T);
    EXPECT_NEAR(id.omega, pr.omega, 1e-3 * pr.omega) << "joint " << j + 1;
    EXPECT_NEAR(id.zeta, pr.zeta, 1e-3 * pr.zeta + 1e-5) << "joint " << j + 1;
    // Frequencies stay within 5 % of the table also at 4 kHz.
    EXPECT_NEAR(id.omega / (2 * kPi), kTableFc[j], 0.05 * kTableFc[j]) << "joint " << j + 1;
  }
}

TEST(JointTorqueController, JointFourCorrectedKsGivesWellDampedLoop) {
  JointTorqueControllerParams p;  // the default carries the corrected value
  EXPECT_EQ(p.k_S[3], kTable1JointFourKsCorrected);
  JointPositionControllerParams pos;
  JointTorqueController c(7, p);
  const double z = c.BlockedLinkDamping(3, kK[3], kB[3], pos.k_D[3]);
  EXPECT_NEAR(z, 0.63, 0.01);
  const std::vector<double> y = SimulateBlockedLink(3, p, pos.k_D[3], 1.0 / 40000.0, 0.1, 10.0);
  const Identified id = IdentifyFromSamples(y, 10.0, 1.0 / 40000.0);
  EXPECT_NEAR(id.zeta, z, 0.05 * z);
}

TEST(JointTorqueController, FilteredDerivativeConvergesToTheTrueRate) {
  JointTorqueControllerParams p;
  p.dtau_filter_cutoff_hz = 500.0;
  JointTorqueController c(7, p);
  VectorX tau = VectorX::Zero(7), dummy = VectorX::Zero(7);
  c.Reset(tau);
  const double T = 2.5e-4;
  for (int k = 1; k <= 400; ++k) {
    tau.setConstant(3.0 * k * T);  // ramp of 3 Nm/s
    c.UpdateTorqueRate(tau, dummy, T);
  }
  for (int j = 0; j < 7; ++j) EXPECT_NEAR(c.torque_rate()[j], 3.0, 1e-9);
}

TEST(JointTorqueController, RejectsInvalidGains) {
  JointTorqueControllerParams p;
  p.k_T[2] = -1.0;
  EXPECT_THROW(JointTorqueController(7, p), ConfigError);
  p = JointTorqueControllerParams();
  p.k_S[0] = -0.1;
  EXPECT_THROW(JointTorqueController(7, p), ConfigError);
  p = JointTorqueControllerParams();
  EXPECT_THROW(JointTorqueController(6, p), ConfigError);
  p.k_T[1] = std::nan("");
  EXPECT_THROW(JointTorqueController(7, p), ConfigError);
}

}  // namespace
}  // namespace orbitank
