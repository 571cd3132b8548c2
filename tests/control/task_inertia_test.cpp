// The singularity floor of the task inertia (task_inertia.hpp): unit-consistent and relative to
// the robot's own scale.
#include "orbitank/control/task_inertia.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <utility>

#include <Eigen/Eigenvalues>

#include "orbitank/common/error.hpp"

namespace orbitank {
namespace {

// A Lambda^-1 with the structure of an arm's: translational block in 1/kg, rotational in
// 1/(kg m^2), a coupling, one weak translational direction.
Matrix6 ArmLikeLambdaInv(double weak) {
  Matrix6 A = Matrix6::Zero();
  A.topLeftCorner<3, 3>() = Vector3(weak, 0.25, 0.29).asDiagonal();
  A.bottomRightCorner<3, 3>() = Vector3(2.7, 7.0, 8.8).asDiagonal();
  A(0, 4) = A(4, 0) = 0.3 * std::sqrt(weak * 7.0);
  return A;
}

Matrix6 BlockScaled(const Matrix6& A, double t, double r) {
  Vector6 d;
  d << Vector3::Constant(t), Vector3::Constant(r);
  return d.asDiagonal() * A * d.asDiagonal();
}

TEST(TaskInertia, AtTheReferenceTheMeasureIsOneAndLambdaIsTheExactInverse) {
  const Matrix6 ref = ArmLikeLambdaInv(0.09);
  TaskInertia ti;
  ti.Configure(ref, 0.25);
  ASSERT_TRUE(ti.Compute(ref));
  EXPECT_NEAR(ti.measure(), 1.0, 1e-12);
  EXPECT_FALSE(ti.singular());
  EXPECT_LT((ti.Lambda() * ref - Matrix6::Identity()).norm(), 1e-10);
  EXPECT_LT((ti.LambdaSqrt() * ti.LambdaSqrt() - ti.Lambda()).norm(), 1e-10 * ti.Lambda().norm());
}

// The same robot in other units (mm instead of m: translational rows x 1000) or 20x lighter
// (Lambda^-1 x 20): the measure and the floor's decision do not change. An absolute floor in
// 1/kg (the old lambda_inv_floor 1e-2) decides differently in each case.
TEST(TaskInertia, TheFloorDoesNotDependOnUnitsOrOnTheRobotsMassScale) {
  const Matrix6 ref = ArmLikeLambdaInv(0.09), now = ArmLikeLambdaInv(0.03);
  TaskInertia base;
  base.Configure(ref, 0.25);
  ASSERT_TRUE(base.Compute(now));
  for (const auto& [t, r] :
       {std::pair{1e3, 1.0}, std::pair{std::sqrt(20.0), std::sqrt(20.0)}, std::pair{1.0, 0.01}}) {
    TaskInertia other;
    other.Configure(BlockScaled(ref, t, r), 0.25);
    ASSERT_TRUE(other.Compute(BlockScaled(now, t, r)));
    EXPECT_NEAR(other.measure(), base.measure(), 1e-9 * base.measure()) << t << " " << r;
    EXPECT_EQ(other.singular(), base.singular());
    // Lambda transforms as the inverse: the same physical inertia.
    const Matrix6 back = BlockScaled(other.Lambda(), t, r);
    EXPECT_LT((back - base.Lambda()).norm(), 1e-8 * base.Lambda().norm());
  }
}

TEST(TaskInertia, NearASingularityTheInertiaStaysBoundedAndTheFlagIsSet) {
  const Matrix6 ref = ArmLikeLambdaInv(0.09);
  TaskInertia ti;
  ti.Configure(ref, 0.25);
  const Vector6 inv_s = ti.scale().cwiseInverse();
  for (double weak : {0.02, 1e-3, 1e-6, 0.0}) {
    ASSERT_TRUE(ti.Compute(ArmLikeLambdaInv(weak)));
    EXPECT_TRUE(ti.singular()) << weak;
    EXPECT_GE(ti.measure(), -1e-12);
    ASSERT_TRUE(ti.Lambda().allFinite() && ti.LambdaSqrt().allFinite());
    // The bound: normalized, no direction heavier than 1 / floor.
    const Matrix6 normalized = inv_s.asDiagonal() * ti.Lambda() * inv_s.asDiagonal();
    const Eigen::SelfAdjointEigenSolver<Matrix6> es(normalized);
    EXPECT_LE(es.eigenvalues().maxCoeff(), (1.0 + 1e-9) / 0.25) << weak;
  }
}

TEST(TaskInertia, ASingularReferenceOrABadFloorIsAConfigError) {
  TaskInertia ti;
  EXPECT_THROW(ti.Configure(ArmLikeLambdaInv(0.0), 0.25), ConfigError);
  EXPECT_THROW(ti.Configure(ArmLikeLambdaInv(0.09), 0.0), ConfigError);
  EXPECT_THROW(ti.Configure(ArmLikeLambdaInv(0.09), 1.0), ConfigError);
  Matrix6 nan = ArmLikeLambdaInv(0.09);
  nan(1, 1) = std::nan("");
  EXPECT_THROW(ti.Configure(nan, 0.25), ConfigError);
  ti.Configure(ArmLikeLambdaInv(0.09), 0.25);
  EXPECT_FALSE(ti.Compute(nan));
}

}  // namespace
}  // namespace orbitank
