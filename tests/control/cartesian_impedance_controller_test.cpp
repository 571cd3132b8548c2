// The Cartesian impedance law (cartesian_impedance_controller.hpp) on the built-in robot, for both
// task models: the dynamically consistent null-space projector (23) of the law's model, the
// task model chosen at construction, and the applied wrench at rest with and without the tank.
#include "orbitank/control/cartesian_impedance_controller.hpp"

#include <gtest/gtest.h>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/builtin_robot.hpp"

namespace orbitank {
namespace {

using testing::FullConfiguration;
using testing::ShapedInertia;

class ImpedanceOnRobot : public ::testing::TestWithParam<CartesianLaw> {};

TEST_P(ImpedanceOnRobot, NullspaceProjectorIsDynamicallyConsistent) {
  const Robot robot = LoadBuiltinRobot();
  CartesianImpedanceParams p;
  p.law = GetParam();
  CartesianImpedanceController c(robot.model, robot.model.tcp_frame, ShapedInertia(robot), p,
                                 robot.HomeConfiguration());
  for (int trial = 0; trial < 5; ++trial) {
    VectorX joints = robot.q_home;
    for (int j = 0; j < 7; ++j) joints[j] += 0.2 * std::sin(1.7 * trial + j);
    c.UpdateKinematics(FullConfiguration(robot, joints), VectorX::Zero(robot.model.nv));
    ASSERT_TRUE(c.UpdateModel());
    const MatrixX& N = c.nullspace_projector();
    const Matrix6X& J = c.task_jacobian();
    // J M^-1 N = 0 with an independent inverse of M.
    const Matrix6X JMN = J * c.task_inertia().inverse() * N;
    EXPECT_LT(JMN.norm(), 1e-9 * (J * c.task_inertia().inverse()).norm()) << "trial " << trial;
    // N^T leaves Cartesian forces alone: N^T J^T = ... and N is a projector: N N = N.
    EXPECT_LT((N * N - N).norm(), 1e-9 * N.norm());
  }
}

TEST_P(ImpedanceOnRobot, TaskModelIsTheChosenLaws) {
  const Robot robot = LoadBuiltinRobot();
  CartesianImpedanceParams p;
  p.law = GetParam();
  const VectorX bt = ShapedInertia(robot);
  CartesianImpedanceController c(robot.model, robot.model.tcp_frame, bt, p,
                                 robot.HomeConfiguration());
  for (int trial = 0; trial < 3; ++trial) {  // home, then two moved poses
    VectorX joints = robot.q_home;
    for (int j = 0; j < 7 && trial > 0; ++j) joints[j] += 0.3 * std::sin(1.3 * trial + j);
    const VectorX q = FullConfiguration(robot, joints);
    c.UpdateKinematics(q, VectorX::Constant(robot.model.nv, 0.1 * trial));
    ASSERT_TRUE(c.UpdateModel());
    EXPECT_EQ(c.law().law(), GetParam());
    // Independent task models: M_sigma (22) / J_gen for (27), M + B_theta / J_m for (36).
    Data d(robot.model);
    const Matrix6X J_full = testing::TcpJacobianAndMassMatrix(robot.model, d, q);
    const MatrixX Mb = d.M.topLeftCorner(6, 6), Mc = d.M.topRightCorner(6, 7);
    MatrixX M = d.M.bottomRightCorner(7, 7);
    M.diagonal() += bt;
    const MatrixX M_sigma = M - Mc.transpose() * Mb.inverse() * Mc;
    Matrix6X J = J_full.rightCols(7);
    if (GetParam() == CartesianLaw::kFloatingBase27) {
      M = M_sigma;
      J -= J_full.leftCols(6) * Mb.inverse() * Mc;
    }
    EXPECT_LT((c.task_inertia() - M).norm(), 1e-9 * M.norm()) << "trial " << trial;
    EXPECT_LT((c.task_jacobian() - J).norm(), 1e-9 * J.norm()) << "trial " << trial;
    // The position loop's plant inertia is M_sigma whatever the law ((27) reuses its task
    // model's, (36) forms it).
    EXPECT_LT((c.PlantJointInertia() - M_sigma).norm(), 1e-9 * M_sigma.norm()) << "trial " << trial;
  }
}

TEST_P(ImpedanceOnRobot, AtRestTheWrenchIsTheFullSpringWithOrWithoutTank) {
  const Robot robot = LoadBuiltinRobot();
  for (bool tank : {true, false}) {
    CartesianImpedanceParams p;
    p.law = GetParam();
    p.tank.enabled = tank;
    CartesianImpedanceController c(robot.model, robot.model.tcp_frame, ShapedInertia(robot), p,
                                   robot.HomeConfiguration());
    VectorX q = FullConfiguration(robot, robot.q_home);
    c.UpdateKinematics(q, VectorX::Zero(robot.model.nv));
    ASSERT_TRUE(c.Activate());
    // Away from the activation pose K_c != K_c_const: the variable part is on (full tank).
    q.tail(7) += (VectorX(7) << 0.02, -0.01, 0.02, 0.01, -0.02, 0.01, 0.0).finished();
    c.UpdateKinematics(q, VectorX::Zero(robot.model.nv));
    ASSERT_TRUE(c.UpdateModel());
    CartesianReference ref;
    ref.X_WD = c.state().X_WT;
    ref.X_WD.translation() += Vector3(0.01, -0.005, 0.002);
    VectorX tau(7);
    const std::uint32_t status = c.Compute(ref, q.tail(7), VectorX::Zero(7), 2.5e-4, tau);
    EXPECT_EQ(status & (kControlTankEmpty | kControlSaturated), 0u);
    // v = 0: no damping, no Phi, no feed-forward: F_c = -A^T K_c(q) e_x.
    const PoseError err = ComputePoseError(c.state().X_WT, ref.X_WD);
    const Vector6 F = -PoseErrorWrench(err, c.gains().gains().K_c * err.e);
    EXPECT_LT((c.state().F_c - F).norm(), 1e-9 * F.norm()) << "tank " << tank;
    EXPECT_GT(c.state().F_var.norm(), 1e-3 * F.norm());
    // (13a): tau_d = J^T F_c + N tau_n.
    VectorX tau_n(7);
    c.nullspace().Compute(q.tail(7), VectorX::Zero(7), tau_n);
    const VectorX expected = c.task_jacobian().transpose() * F + c.nullspace_projector() * tau_n;
    EXPECT_LT((tau - expected).norm(), 1e-9 * expected.norm());
  }
}

INSTANTIATE_TEST_SUITE_P(BothLaws, ImpedanceOnRobot,
                         ::testing::Values(CartesianLaw::kFixedBaseP4_36,
                                           CartesianLaw::kFloatingBase27));

}  // namespace
}  // namespace orbitank
