// The allocation counter itself must see allocations, or every "allocates nothing" test is void.
#include <Eigen/Core>
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "orbitank/common/embedded_files.hpp"
#include "testing/malloc_counter.hpp"

namespace orbitank::testing {

TEST(AllocationCounter, SeesEigenVectorAndNew) {
  AllocationCounter c;
  Eigen::VectorXd v(100);
  v.setZero();
  EXPECT_GE(c.count(), 1u);
  const auto before = c.count();
  std::vector<int> xs(50, 1);
  EXPECT_GT(c.count(), before);
  const auto before2 = c.count();
  auto p = std::make_unique<double[]>(10);
  EXPECT_GT(c.count(), before2);
  EXPECT_EQ(xs.size(), 50u);
  EXPECT_EQ(v.size(), 100);
  p[0] = 1.0;
  EXPECT_EQ(p[0], 1.0);
}

TEST(AllocationCounter, ZeroForFixedSizeWork) {
  Eigen::Matrix<double, 6, 6> a = Eigen::Matrix<double, 6, 6>::Identity();
  AllocationCounter c;
  for (int i = 0; i < 10; ++i) a = a * a + a;
  EXPECT_EQ(c.count(), 0u);
  EXPECT_GT(a(0, 0), 0.0);
}

TEST(EmbeddedFiles, LookupOfMissingPathIsEmpty) {
  EXPECT_FALSE(EmbeddedFile("no/such/file.yaml").has_value());
}

}  // namespace orbitank::testing
