// Task model of the floating-base law (27): M_sigma (22) and J_gen from the blocks of M_s (4),
// independent of ComputeReducedDynamics; the law is chosen for (27) on a floating model only.
#include "orbitank/control/floating_base_law.hpp"

#include <gtest/gtest.h>

#include "orbitank/robot/robot_loader.hpp"
#include "testing/builtin_robot.hpp"

namespace orbitank {
namespace {


TEST(FloatingBaseLaw, TaskModelIsTheSchurComplementAndTheGeneralizedJacobian) {
  const Robot robot = LoadBuiltinRobot();
  const Model& model = robot.model;
  Data data(model);
  const VectorX q = testing::FullConfiguration(robot, robot.q_home);
  const Matrix6X J_full = testing::TcpJacobianAndMassMatrix(model, data, q);
  const VectorX b = testing::ShapedInertia(robot);
  MatrixX M;
  Matrix6X J;
  FloatingBaseLaw().TaskModel(model, data, J_full, b, M, J);
  // (22) from the blocks of M_s.
  const MatrixX Mb = data.M.topLeftCorner(6, 6), Mc = data.M.topRightCorner(6, 7);
  MatrixX Ms = data.M.bottomRightCorner(7, 7);
  Ms.diagonal() += b;
  Ms -= Mc.transpose() * Mb.inverse() * Mc;
  EXPECT_LT((Ms - M).norm(), 1e-9 * Ms.norm());
  // Generalized Jacobian: x_dot = (J_m - J_b M_b^-1 M_c) q_dot at zero momentum.
  const Matrix6X Jgen = J_full.rightCols(7) - J_full.leftCols(6) * Mb.inverse() * Mc;
  EXPECT_LT((Jgen - J).norm(), 1e-9 * Jgen.norm());
}

TEST(FloatingBaseLaw, IsChosenForLaw27OnAFloatingModelOnly) {
  const Model floating = LoadBuiltinRobot(BaseType::kFloating).model;
  const Model fixed = LoadBuiltinRobot(BaseType::kFixed).model;
  const auto full = MakeCartesianLaw(CartesianLaw::kFloatingBase27, floating);
  EXPECT_EQ(full->law(), CartesianLaw::kFloatingBase27);
  EXPECT_EQ(full->held_dofs(), 0);
  // On a fixed base there is nothing to reduce: (27) is the fixed-base model.
  const auto welded = MakeCartesianLaw(CartesianLaw::kFloatingBase27, fixed);
  EXPECT_EQ(welded->law(), CartesianLaw::kFixedBaseP4_36);
  EXPECT_EQ(welded->held_dofs(), 0);
}

}  // namespace
}  // namespace orbitank
