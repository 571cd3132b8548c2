// The free body (the target): Newton-Euler rates, energy and momentum against hand-computed
// values, and the local-coordinate composition X0 exp(xi).
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/plant/free_body.hpp"

namespace orbitank {
namespace {

using plant::BodyState;
using plant::FreeBody;

BodyState Spinning() {
  BodyState s;
  s.p = Vector3(1.0, 2.0, 3.0);
  s.R = Eigen::AngleAxisd(0.5 * M_PI, Vector3::UnitZ()).toRotationMatrix();  // body x = world y
  s.V << 0.1, 0.0, 0.0, 0.0, 0.0, 2.0;  // moving along body x, spinning about body z
  return s;
}

TEST(FreeBody, RatesAreNewtonEulerAboutTheCom) {
  const FreeBody body(4.0, Vector3(1.0, 2.0, 3.0).asDiagonal());
  const BodyState s = Spinning();
  VectorX dx = VectorX::Zero(14);
  Vector6 wrench;
  wrench << 0.0, 8.0, 0.0, 0.0, 0.0, 6.0;  // 8 N along world y = body x; 6 Nm about z
  body.Rates(s, wrench, Vector3(0.0, 0.0, -1.0), dx, 2);
  EXPECT_EQ(dx.segment<6>(2), s.V);  // the pose block's rate is the body twist
  // v_dot = f_b / m - w x v = (2, 0, -1) - (0, 0.2, 0): f_b = (8, 0, 0) + m g, g along body z.
  EXPECT_NEAR(dx[8], 2.0, 1e-14);
  EXPECT_NEAR(dx[9], -0.2, 1e-14);
  EXPECT_NEAR(dx[10], -1.0, 1e-14);
  // w_dot = I^-1 (n - w x I w) = (0, 0, 6 / 3) (w parallel to a principal axis).
  EXPECT_NEAR(dx[11], 0.0, 1e-14);
  EXPECT_NEAR(dx[12], 0.0, 1e-14);
  EXPECT_NEAR(dx[13], 2.0, 1e-14);
  EXPECT_EQ(dx[0], 0.0);
  EXPECT_EQ(dx[1], 0.0);
}

TEST(FreeBody, EnergyAndMomentum) {
  const FreeBody body(4.0, Vector3(1.0, 2.0, 3.0).asDiagonal());
  const BodyState s = Spinning();
  EXPECT_NEAR(body.KineticEnergy(s), 0.5 * 4.0 * 0.01 + 0.5 * 3.0 * 4.0, 1e-14);
  EXPECT_NEAR(body.GravityPotential(s, Vector3(0.0, 0.0, -9.81)), 4.0 * 9.81 * 3.0, 1e-12);
  const Vector6 h = body.Momentum(s);
  const Vector3 p(0.0, 0.4, 0.0);  // m v in world axes
  EXPECT_LT((h.head<3>() - p).norm(), 1e-14);
  EXPECT_LT((h.tail<3>() - (s.p.cross(p) + Vector3(0.0, 0.0, 6.0))).norm(), 1e-14);
}

TEST(FreeBody, ComposeIsX0TimesExp) {
  const BodyState x0 = Spinning();
  VectorX x = VectorX::Zero(12);
  x.segment<6>(0) << 0.2, 0.0, 0.0, 0.0, 0.0, 0.0;  // pure body-x translation
  x.segment<6>(6) << 1.0, 2.0, 3.0, 4.0, 5.0, 6.0;
  BodyState out;
  FreeBody::Compose(x0, x, 0, &out);
  EXPECT_LT((out.p - (x0.p + Vector3(0.0, 0.2, 0.0))).norm(), 1e-14);  // body x = world y
  EXPECT_LT((out.R - x0.R).norm(), 1e-14);
  EXPECT_EQ(out.V, x0.V + x.segment<6>(6));
  x.segment<6>(0) << 0.0, 0.0, 0.0, 0.0, 0.0, 0.3;  // rotation about body z
  FreeBody::Compose(x0, x, 0, &out);
  const Matrix3 R = x0.R * Eigen::AngleAxisd(0.3, Vector3::UnitZ()).toRotationMatrix();
  EXPECT_LT((out.R - R).norm(), 1e-14);
  EXPECT_LT((out.p - x0.p).norm(), 1e-14);
}

}  // namespace
}  // namespace orbitank
