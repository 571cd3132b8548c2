// Task model of the law (36) under P.4 (30): the arm block of M_s plus the shaped motor inertia,
// the arm columns of the TCP Jacobian, the base twist held.
#include "orbitank/control/fixed_base_law.hpp"

#include <gtest/gtest.h>

#include "orbitank/robot/robot_loader.hpp"
#include "testing/builtin_robot.hpp"

namespace orbitank {
namespace {

TEST(FixedBaseLaw, TaskModelIsTheArmBlockWithTheShapedMotorInertia) {
  const Robot robot = LoadBuiltinRobot();
  const Model& model = robot.model;
  Data data(model);
  VectorX q = testing::FullConfiguration(robot, robot.q_home);
  q.head<3>() << 0.3, -0.2, 0.1;  // the base pose is kept, only its motion is held
  const Matrix6X J_full = testing::TcpJacobianAndMassMatrix(model, data, q);
  const VectorX b = VectorX::LinSpaced(7, 0.1, 0.7);
  const auto law = MakeCartesianLaw(CartesianLaw::kFixedBaseP4_36, model);
  EXPECT_EQ(law->law(), CartesianLaw::kFixedBaseP4_36);
  EXPECT_EQ(law->held_dofs(), 6);
  MatrixX M;
  Matrix6X J;
  law->TaskModel(model, data, J_full, b, M, J);
  for (int i = 0; i < 7; ++i) {
    for (int j = 0; j < 7; ++j) {
      EXPECT_EQ(M(i, j), data.M(6 + i, 6 + j) + (i == j ? b[i] : 0.0));
    }
  }
  EXPECT_EQ(J, J_full.rightCols(7));
}

TEST(FixedBaseLaw, DriftOfTheVelocityProductsIsTheArmTerm) {
  // (20) without J_dot v: x_dd0 = -J_m (M + B_theta)^-1 b_m, the base rows of b ignored.
  const Model model = LoadBuiltinRobot().model;
  Data data(model);
  Matrix6X J_full = Matrix6X::Zero(6, model.nv), JMinv(6, 7);
  for (int i = 0; i < JMinv.size(); ++i) JMinv(i) = std::sin(0.3 * i + 0.1);
  VectorX b = VectorX::LinSpaced(model.nv, -1.0, 2.0);
  VectorX tmp(7);
  Vector6 xdd0;
  FixedBaseLaw(6).BiasDrift(data, b, J_full, JMinv, tmp, xdd0);
  const Vector6 expected = -JMinv * b.tail(7);
  EXPECT_LT((xdd0 - expected).norm(), 1e-14 * expected.norm());
  b.head<6>().setConstant(1e3);
  FixedBaseLaw(6).BiasDrift(data, b, J_full, JMinv, tmp, xdd0);
  EXPECT_LT((xdd0 - expected).norm(), 1e-14 * expected.norm());
}

}  // namespace
}  // namespace orbitank
