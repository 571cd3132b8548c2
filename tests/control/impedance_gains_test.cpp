// Eq. (7) gains (the modes of docs/interpretation.md), on the built-in robot and on given Lambda.
// The null-space projector is tested in cartesian_impedance_controller_test.cpp, M_sigma (22) in
// floating_base_law_test.cpp.
#include "orbitank/control/impedance_gains.hpp"

#include <gtest/gtest.h>
#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"
#include "orbitank/control/cartesian_impedance_controller.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/builtin_robot.hpp"

namespace orbitank {
namespace {

using testing::FullConfiguration;
using testing::ShapedInertia;

// Matrix geometric mean A # B = A^1/2 (A^-1/2 B A^-1/2)^1/2 A^1/2 (independent reference).
Matrix6 GeometricMean(const Matrix6& A, const Matrix6& B) {
  Eigen::SelfAdjointEigenSolver<Matrix6> ea(A);
  const Matrix6 As = ea.operatorSqrt(), Ais = ea.operatorInverseSqrt();
  Eigen::SelfAdjointEigenSolver<Matrix6> em(Ais * B * Ais);
  return As * em.operatorSqrt() * As;
}

bool Spd(const Matrix6& A) {
  return A.isApprox(A.transpose(), 1e-10) &&
         Eigen::SelfAdjointEigenSolver<Matrix6>(A).eigenvalues().minCoeff() > 0.0;
}

class GainsOnRobot : public ::testing::TestWithParam<CartesianLaw> {};

TEST_P(GainsOnRobot, NominalModeReproducesTable2AtActivationAndPQIsLambda) {
  const Robot robot = LoadBuiltinRobot();
  CartesianImpedanceParams p;
  p.law = GetParam();
  CartesianImpedanceController c(robot.model, robot.model.tcp_frame, ShapedInertia(robot), p,
                                 robot.HomeConfiguration());
  VectorX q = FullConfiguration(robot, robot.q_home);
  c.UpdateKinematics(q, VectorX::Zero(robot.model.nv));
  ASSERT_TRUE(c.Activate());
  const ImpedanceGains& g = c.gains().gains();
  const Matrix6 Lambda = c.state().Lambda;
  const Matrix6 K_table = (Vector6() << 800, 800, 800, 200, 200, 200).finished().asDiagonal();
  EXPECT_LT((g.P * g.Q - Lambda).norm(), 1e-9 * Lambda.norm());  // Lambda = P Q
  EXPECT_LT((g.K_c - K_table).norm(), 1e-8 * K_table.norm());    // K_c(q0) = Table 2
  EXPECT_TRUE(Spd(g.D_c));
  // Uniform xi: D_c = 2 xi (Lambda # K_c) (docs/interpretation.md#eq-7).
  EXPECT_LT((g.D_c - 2 * 0.7 * GeometricMean(Lambda, g.K_c)).norm(), 1e-8 * g.D_c.norm());
  // Lambda is the operational-space inertia of the law's model (independent inverse).
  const Matrix6 Linv =
      c.task_jacobian() * c.task_inertia().inverse() * c.task_jacobian().transpose();
  EXPECT_LT((Lambda * Linv - Matrix6::Identity()).norm(), 1e-8);
  // Elsewhere K_c follows Lambda(q), still with Lambda = P Q and SPD K_c, D_c.
  q.tail(7) += (VectorX(7) << 0.3, -0.2, 0.4, 0.25, -0.3, 0.2, 0.1).finished();
  c.UpdateKinematics(q, VectorX::Zero(robot.model.nv));
  ASSERT_TRUE(c.UpdateModel());
  const ImpedanceGains& g2 = c.gains().gains();
  EXPECT_LT((g2.P * g2.Q - c.state().Lambda).norm(), 1e-9 * c.state().Lambda.norm());
  EXPECT_TRUE(Spd(g2.K_c));
  EXPECT_TRUE(Spd(g2.D_c));
  EXPECT_GT((g2.K_c - K_table).norm(), 1e-3 * K_table.norm());
  // The generalized modes keep K_w: Q K_c^-1... e_xq = Q e_x decouples (9).
  const Matrix6 Kq = g2.Q.transpose().inverse() * g2.K_c * g2.Q.inverse();
  EXPECT_LT((Kq - Matrix6(g2.K_w.cwiseAbs2().asDiagonal())).norm(), 1e-6 * Kq.norm());
}

INSTANTIATE_TEST_SUITE_P(BothLaws, GainsOnRobot,
                         ::testing::Values(CartesianLaw::kFixedBaseP4_36,
                                           CartesianLaw::kFloatingBase27));

TEST(ImpedanceGains, ConstantAndLiteralModes) {
  Matrix6 G;
  for (int i = 0; i < 36; ++i) G(i) = std::sin(0.7 * i + 0.3);
  const Matrix6 Lambda = G * G.transpose() + 3 * Matrix6::Identity();
  Eigen::SelfAdjointEigenSolver<Matrix6> es(Lambda);
  const Matrix6 Ls = es.operatorSqrt();
  ImpedanceGainParams p;
  p.mode = ImpedanceGainMode::kConstant;
  ImpedanceGainScheduler s(p);
  ASSERT_TRUE(s.Activate(Lambda));
  const Matrix6 K_d = p.stiffness.asDiagonal();
  EXPECT_LT((s.gains().K_c - K_d).norm(), 1e-8 * K_d.norm());
  EXPECT_LT((s.gains().D_c - 1.4 * GeometricMean(Lambda, K_d)).norm(), 1e-8 * s.gains().D_c.norm());
  EXPECT_LT((s.K_c_const() - K_d).norm(), 1e-12);
  p.mode = ImpedanceGainMode::kLiteral;
  ImpedanceGainScheduler l(p);
  ASSERT_TRUE(l.Activate(Lambda));
  EXPECT_LT((l.gains().K_c - Ls * K_d * Ls).norm(), 1e-8 * l.gains().K_c.norm());
  EXPECT_LT((l.K_c_const() - 0.5 * l.gains().K_c).norm(), 1e-8 * l.gains().K_c.norm());
}

TEST(ImpedanceGains, RejectsInvalidParameters) {
  ImpedanceGainParams p;
  p.damping_ratio[1] = 0.0;
  EXPECT_THROW(ImpedanceGainScheduler{p}, ConfigError);
  p = ImpedanceGainParams();
  p.k_const_scale = -0.5;
  EXPECT_THROW(ImpedanceGainScheduler{p}, ConfigError);
  p = ImpedanceGainParams();
  p.use_explicit_K_const = true;
  p.K_const = Matrix6::Identity();
  p.K_const(0, 1) = 5.0;  // not symmetric
  EXPECT_THROW(ImpedanceGainScheduler{p}, ConfigError);
  ImpedanceGainScheduler ok{ImpedanceGainParams()};
  EXPECT_FALSE(ok.Activate(-Matrix6::Identity()));
}

}  // namespace
}  // namespace orbitank
