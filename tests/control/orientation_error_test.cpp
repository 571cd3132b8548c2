// The one orientation-error definition (orientation_error.hpp): exact rate map, potential
// consistency, hemisphere handling and behaviour near 180 degrees.
#include "orbitank/control/orientation_error.hpp"

#include <cmath>
#include <random>

#include <gtest/gtest.h>

namespace orbitank {
namespace {

constexpr double kPi = 3.14159265358979323846;

Matrix3 RandomRotation(std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Quaternion q(n(rng), n(rng), n(rng), n(rng));
  q.normalize();
  return q.toRotationMatrix();
}

Isometry3 Pose(const Matrix3& R, const Vector3& p) {
  Isometry3 X = Isometry3::Identity();
  X.linear() = R;
  X.translation() = p;
  return X;
}

Matrix3 Exp(const Vector3& w) {
  const double a = w.norm();
  if (a < 1e-15) return Matrix3::Identity();
  return Eigen::AngleAxisd(a, w / a).toRotationMatrix();
}

TEST(OrientationError, RateMapIsTheExactDerivative) {
  std::mt19937 rng(7);
  std::normal_distribution<double> n(0.0, 1.0);
  for (int trial = 0; trial < 50; ++trial) {
    const Matrix3 R = RandomRotation(rng), R_d = RandomRotation(rng);
    const Vector3 p(n(rng), n(rng), n(rng)), p_d(n(rng), n(rng), n(rng));
    Vector6 V;
    for (int i = 0; i < 6; ++i) V[i] = n(rng);
    const PoseError e0 = ComputePoseError(Pose(R, p), Pose(R_d, p_d));
    if (e0.eta < 0.05) continue;  // the hemisphere switch is not differentiable at eta = 0
    const double h = 1e-6;
    const Isometry3 Xp = Pose(Exp(h * V.tail<3>()) * R, p + h * V.head<3>());
    const Isometry3 Xm = Pose(Exp(-h * V.tail<3>()) * R, p - h * V.head<3>());
    const Vector6 fd = (ComputePoseError(Xp, Pose(R_d, p_d)).e - ComputePoseError(Xm, Pose(R_d, p_d)).e) / (2 * h);
    EXPECT_LT((fd - PoseErrorRate(e0, V)).norm(), 1e-6) << "trial " << trial;
  }
}

TEST(OrientationError, AppliedWrenchIsTheGradientOfTheSpringPotential) {
  // F = -A^T K e_x with U = 1/2 e_x^T K e_x (K SPD, coupled): dU/dt = -F^T V.
  std::mt19937 rng(11);
  std::normal_distribution<double> n(0.0, 1.0);
  Matrix6 G;
  for (int i = 0; i < 36; ++i) G(i) = n(rng);
  const Matrix6 K = G * G.transpose() + Matrix6::Identity();
  for (int trial = 0; trial < 30; ++trial) {
    const Matrix3 R = RandomRotation(rng), R_d = RandomRotation(rng);
    const Vector3 p(n(rng), n(rng), n(rng));
    Vector6 V;
    for (int i = 0; i < 6; ++i) V[i] = n(rng);
    const PoseError e0 = ComputePoseError(Pose(R, p), Pose(R_d, Vector3::Zero()));
    if (e0.eta < 0.05) continue;
    const Vector6 F = -PoseErrorWrench(e0, K * e0.e);
    auto U = [&](double h) {
      const PoseError e = ComputePoseError(Pose(Exp(h * V.tail<3>()) * R, p + h * V.head<3>()),
                                           Pose(R_d, Vector3::Zero()));
      return 0.5 * e.e.dot(K * e.e);
    };
    const double h = 1e-6;
    const double dU = (U(h) - U(-h)) / (2 * h);
    EXPECT_NEAR(dU, -F.dot(V), 1e-5 * (1.0 + std::abs(dU)));
  }
}

TEST(OrientationError, SmallAngleIsTheRotationVectorAndStiffnessIsUnscaled) {
  const Vector3 axis = Vector3(1, 2, -0.5).normalized();
  const double a = 1e-3;
  const PoseError e = ComputePoseError(Pose(Eigen::AngleAxisd(a, axis).toRotationMatrix(), Vector3::Zero()),
                                       Isometry3::Identity());
  EXPECT_LT((e.e.tail<3>() - a * axis).norm(), 1e-9);
  EXPECT_NEAR(e.angle, a, 1e-12);
}

TEST(OrientationError, NearHalfTurnTorqueIsContinuousWithMagnitudeKSinAngle) {
  const double k = 200.0;
  const Vector3 axis = Vector3(0.3, -0.4, 0.866).normalized();
  const Matrix3 R_d = Eigen::AngleAxisd(0.7, Vector3::UnitY()).toRotationMatrix();
  Vector3 prev_torque = Vector3::Zero();
  bool have_prev = false;
  for (double ang = kPi - 0.05; ang <= kPi + 0.05; ang += 0.001) {
    const Matrix3 R = Eigen::AngleAxisd(ang, axis).toRotationMatrix() * R_d;
    const PoseError e = ComputePoseError(Pose(R, Vector3::Zero()), Pose(R_d, Vector3::Zero()));
    EXPECT_GE(e.eta, 0.0);
    EXPECT_LE(e.angle, kPi + 1e-12);
    EXPECT_NEAR(e.angle, ang <= kPi ? ang : 2 * kPi - ang, 1e-9);
    Vector6 f = Vector6::Zero();
    f.tail<3>() = k * e.e.tail<3>();
    const Vector3 torque = -PoseErrorWrench(e, f).tail<3>();
    EXPECT_NEAR(torque.norm(), k * std::abs(std::sin(ang)), 1e-9);
    // Restoring: the torque turns back along the short way, i.e. along -axis for ang < pi.
    if (std::abs(ang - kPi) > 1e-3) {
      EXPECT_LT(torque.dot(axis) * (ang < kPi ? 1.0 : -1.0), 0.0);
    }
    if (have_prev) {
      EXPECT_LT((torque - prev_torque).norm(), 1.01 * k * 0.001) << "torque jump at " << ang;
    }
    prev_torque = torque;
    have_prev = true;
  }
}

TEST(OrientationError, HemisphereChoiceGivesTheShortRotation) {
  std::mt19937 rng(3);
  for (int trial = 0; trial < 100; ++trial) {
    const Matrix3 R = RandomRotation(rng), R_d = RandomRotation(rng);
    const Quaternion q = OrientationErrorQuaternion(R, R_d);
    EXPECT_GE(q.w(), 0.0);
    EXPECT_LT((q.toRotationMatrix() - R * R_d.transpose()).norm(), 1e-9);
    const PoseError e = ComputePoseError(Pose(R, Vector3::Zero()), Pose(R_d, Vector3::Zero()));
    const double ang = Eigen::AngleAxisd(R * R_d.transpose()).angle();
    EXPECT_NEAR(e.angle, ang, 1e-7);
  }
}

}  // namespace
}  // namespace orbitank
