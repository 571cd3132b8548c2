// JacobiEigen6 against Eigen's tridiagonal QR solver, cold and warm-started.
#include "orbitank/common/jacobi_eigen.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "testing/malloc_counter.hpp"

namespace orbitank {
namespace {

Matrix6 RandomSymmetric(std::mt19937& rng, bool spd) {
  std::uniform_real_distribution<double> U(-1.0, 1.0);
  Matrix6 A;
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j) A(i, j) = U(rng);
  if (spd) return A * A.transpose() + 1e-3 * Matrix6::Identity();
  return 0.5 * (A + A.transpose());
}

Vector6 Sorted(Vector6 v) {
  std::sort(v.data(), v.data() + 6);
  return v;
}

// Eigenvalues against Eigen, reconstruction and orthonormality, all relative to |A|.
void ExpectDecomposes(const JacobiEigen6& j, const Matrix6& A) {
  const Eigen::SelfAdjointEigenSolver<Matrix6> ref(A);
  const double scale = A.norm();
  EXPECT_LT((Sorted(j.eigenvalues()) - ref.eigenvalues()).cwiseAbs().maxCoeff(), 1e-13 * scale);
  const Matrix6& V = j.eigenvectors();
  EXPECT_LT((V * j.eigenvalues().asDiagonal() * V.transpose() - A).norm(), 1e-13 * scale);
  EXPECT_LT((V.transpose() * V - Matrix6::Identity()).norm(), 1e-13);
}

TEST(JacobiEigen6, ColdStartMatchesEigenOnRandomSymmetricMatrices) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const Matrix6 A = RandomSymmetric(rng, trial % 2 == 0);
    JacobiEigen6 j;
    ASSERT_TRUE(j.Compute(A)) << trial;
    ExpectDecomposes(j, A);
  }
}

TEST(JacobiEigen6, RepeatedAndZeroEigenvalues) {
  JacobiEigen6 j;
  ASSERT_TRUE(j.Compute(Matrix6::Identity()));
  ExpectDecomposes(j, Matrix6::Identity());
  ASSERT_TRUE(j.Compute(Matrix6::Zero()));
  EXPECT_EQ(j.eigenvalues().cwiseAbs().maxCoeff(), 0.0);
  // A rank-2 matrix with a four-fold zero eigenvalue and a rotated repeated pair.
  std::mt19937 rng(3);
  const Matrix6 V = Eigen::HouseholderQR<Matrix6>(RandomSymmetric(rng, false)).householderQ();
  const Vector6 mu = (Vector6() << 2.0, 2.0, 0.0, 0.0, 0.0, 0.0).finished();
  const Matrix6 A = V * mu.asDiagonal() * V.transpose();
  j.Reset();
  ASSERT_TRUE(j.Compute(A));
  ExpectDecomposes(j, A);
}

TEST(JacobiEigen6, SmallEigenvaluesOfIllConditionedSpdMatrixAreAccurateAndPositive) {
  // Eigenvalues from 1 down to 1e-10 in a random basis: the smallest ones are what the
  // singularity floor of Lambda^-1 acts on.
  std::mt19937 rng(11);
  const Matrix6 V = Eigen::HouseholderQR<Matrix6>(RandomSymmetric(rng, false)).householderQ();
  const Vector6 mu = (Vector6() << 1.0, 1e-2, 1e-4, 1e-6, 1e-8, 1e-10).finished();
  const Matrix6 A = V * mu.asDiagonal() * V.transpose();
  JacobiEigen6 j;
  ASSERT_TRUE(j.Compute(A));
  const Vector6 got = Sorted(j.eigenvalues());
  const Vector6 want = Sorted(mu);
  // Absolute accuracy at rounding level of |A| (any backward-stable method reaches this).
  EXPECT_LT((got - want).cwiseAbs().maxCoeff(), 1e-14);
  EXPECT_GT(got.minCoeff(), 0.0);
}

TEST(JacobiEigen6, WarmStartTracksASlowlyVaryingMatrixInFewSweeps) {
  // Like Lambda^-1(q(t)) between model updates: a smooth path of SPD matrices.
  std::mt19937 rng(5);
  const Matrix6 A0 = RandomSymmetric(rng, true), A1 = RandomSymmetric(rng, false);
  JacobiEigen6 j;
  int total_sweeps = 0, max_sweeps = 0;
  const int steps = 20000;
  for (int k = 0; k < steps; ++k) {
    const double t = 1e-4 * k;
    const Matrix6 A = A0 + 0.3 * std::sin(t) * A1;
    ASSERT_TRUE(j.Compute(A)) << k;
    if (k > 0) {
      total_sweeps += j.last_sweeps();
      max_sweeps = std::max(max_sweeps, j.last_sweeps());
    }
    if (k % 1000 == 0 || k == steps - 1) ExpectDecomposes(j, A);
  }
  // Every sweep counted includes the final one that finds nothing left to rotate.
  EXPECT_LE(static_cast<double>(total_sweeps) / (steps - 1), 3.0);
  EXPECT_LE(max_sweeps, 4);
}

TEST(JacobiEigen6, NonFiniteInputIsRejectedAndTheNextCallRecovers) {
  JacobiEigen6 j;
  Matrix6 A = Matrix6::Identity();
  A(2, 3) = A(3, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(j.Compute(A));
  std::mt19937 rng(1);
  const Matrix6 B = RandomSymmetric(rng, true);
  ASSERT_TRUE(j.Compute(B));
  ExpectDecomposes(j, B);
}

TEST(JacobiEigen6, ComputeAllocatesNothing) {
  std::mt19937 rng(2);
  const Matrix6 A = RandomSymmetric(rng, true);
  JacobiEigen6 j;
  testing::AllocationCounter c;
  for (int k = 0; k < 100; ++k) j.Compute(A + 1e-3 * k * Matrix6::Identity());
  EXPECT_EQ(c.count(), 0u);
}

}  // namespace
}  // namespace orbitank
