// Agreement with MuJoCo 2.2.2, an independent rigid-body engine: mass matrix, bias C v + g,
// TCP Jacobian and forward dynamics within 1e-9 relative, on the iiwa-like model and on random
// trees (floating and fixed base, with gravity), at random states (fixed seeds).
#include <gtest/gtest.h>

#ifdef ORBITANK_HAVE_MUJOCO
#include <random>
#include <vector>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/mujoco_bridge.hpp"
#include "testing/random_model.hpp"

namespace orbitank {
namespace {

using testing::MujocoBridge;

constexpr double kTol = 1e-9;

double RelErr(const MatrixX& a, const MatrixX& b) { return (a - b).norm() / std::max(b.norm(), 1e-300); }

void CompareWithMujoco(const Model& model, std::uint32_t seed, int trials) {
  SCOPED_TRACE(model.name);
  Data data(model);
  MujocoBridge mj(model);
  std::mt19937 rng(seed);
  Matrix6X J(6, model.nv);
  for (int t = 0; t < trials; ++t) {
    const VectorX q = testing::RandomConfiguration(model, rng);
    const VectorX v = testing::RandomVector(model.nv, rng, 1.0);
    VectorX tau = testing::RandomVector(model.nv, rng, 20.0);
    if (t % 2 == 0 && model.floating()) tau.head<6>().setZero();  // free-floating: no base wrench
    mj.SetState(q, v);

    const MatrixX M = Crba(model, data, q);
    const MatrixX M_mj = mj.MassMatrix();
    EXPECT_LT(RelErr(M, M_mj), kTol) << "mass matrix, trial " << t;

    const VectorX nle = NonLinearEffects(model, data, q, v);
    const VectorX nle_mj = mj.Bias();
    EXPECT_LT(RelErr(nle, nle_mj), kTol) << "bias, trial " << t;

    ForwardKinematics(model, data, q);
    for (int f = 0; f < static_cast<int>(model.frames.size()); ++f) {
      FrameJacobian(model, data, f, ReferenceFrame::kWorld, J);
      const Matrix6X J_mj = mj.FrameJacobian(f);
      EXPECT_LT(RelErr(J, J_mj), kTol) << "Jacobian of frame " << f << ", trial " << t;
      // frame position against MuJoCo's site position
      const Eigen::Map<const Vector3> site_pos(mj.d()->site_xpos + 3 * mj.site(f));
      EXPECT_LT((data.X_WF[static_cast<std::size_t>(f)].translation() - site_pos).norm(),
                1e-12 * (1.0 + site_pos.norm()));
    }

    const VectorX ddq = ForwardDynamics(model, data, q, v, tau);
    const VectorX ddq_mj = mj.ForwardDynamics(tau);
    EXPECT_LT(RelErr(ddq, ddq_mj), kTol) << "forward dynamics, trial " << t;
    EXPECT_LT(RelErr(ForwardDynamicsCrba(model, data, q, v, tau), ddq_mj), kTol)
        << "forward dynamics (CRBA + LTDL), trial " << t;
  }
}

TEST(MujocoComparison, BuiltinRobotFloatingBase) {
  const Robot robot = LoadBuiltinRobot(BaseType::kFloating);
  ASSERT_EQ(robot.model.nv, 13);
  CompareWithMujoco(robot.model, 91, 20);
  Model with_gravity = robot.model;
  with_gravity.gravity = StandardGravity();
  CompareWithMujoco(with_gravity, 92, 10);
}

TEST(MujocoComparison, BuiltinRobotFixedBaseWithGravity) {
  const Robot robot = LoadBuiltinRobot(BaseType::kFixed);
  ASSERT_EQ(robot.model.nv, 7);
  CompareWithMujoco(robot.model, 93, 20);
}

TEST(MujocoComparison, IiwaLikeFloatingBase) {
  CompareWithMujoco(testing::MakeIiwaLikeModel(BaseType::kFloating), 101, 20);
}

TEST(MujocoComparison, IiwaLikeFloatingBaseWithGravity) {
  Model model = testing::MakeIiwaLikeModel(BaseType::kFloating);
  model.gravity = Vector3(0.3, -0.2, -9.81);
  CompareWithMujoco(model, 102, 10);
}

TEST(MujocoComparison, IiwaLikeFixedBaseWithGravity) {
  CompareWithMujoco(testing::MakeIiwaLikeModel(BaseType::kFixed), 103, 20);
}

TEST(MujocoComparison, RandomTrees) {
  for (std::uint32_t seed = 200; seed < 224; ++seed) {
    testing::RandomModelOptions opt;
    opt.njoints = 1 + static_cast<int>(seed % 12);
    opt.base = seed % 3 == 0 ? BaseType::kFixed : BaseType::kFloating;
    opt.branch_probability = seed % 4 == 0 ? 0.0 : 0.4;
    opt.prismatic_probability = 0.25;
    opt.gravity = seed % 5 != 0;
    CompareWithMujoco(testing::MakeRandomModel(seed, opt), seed, 4);
  }
}

/// The comparison must catch a wrong mass matrix or a Jacobian sign error: perturb our model
/// (not MuJoCo's) and expect a clear disagreement.
TEST(MujocoComparison, DetectsPerturbedModel) {
  const Model model = testing::MakeIiwaLikeModel(BaseType::kFloating);
  MujocoBridge mj(model);
  Model wrong = model;
  wrong.inertia[3].inertia_com(0, 0) *= 1.01;
  wrong.axis[4] = -wrong.axis[4];
  Data data(wrong);
  std::mt19937 rng(7);
  const VectorX q = testing::RandomConfiguration(model, rng);
  const VectorX v = testing::RandomVector(model.nv, rng, 1.0);
  mj.SetState(q, v);
  EXPECT_GT(RelErr(Crba(wrong, data, q), mj.MassMatrix()), 100 * kTol);
  ForwardKinematics(wrong, data, q);
  Matrix6X J(6, model.nv);
  FrameJacobian(wrong, data, 0, ReferenceFrame::kWorld, J);
  EXPECT_GT(RelErr(J, mj.FrameJacobian(0)), 100 * kTol);
}

}  // namespace
}  // namespace orbitank
#endif
