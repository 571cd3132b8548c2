// The integrator converges at its order: halving the step cuts the error ~16x (RK4), for the
// Lie-group base rotation too (RKMK with the dexp^-1 correction), and the plant as a whole.
#include <gtest/gtest.h>

#include <cmath>

#include "../../src/plant/integrator.hpp"
#include "../../src/plant/plant_model.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

using plant::LieRk4;
using plant::PoseBlock;
using plant::PoseChart;

// Torque-free asymmetric rigid body: pose X = (R, p), body twist V = [v; w]:
// m (v_dot + w x v) = 0, I w_dot + w x I w = 0. State x = [xi (6) | dV (6)].
class FreeBody final : public plant::OdeSystem {
 public:
  explicit FreeBody(bool correct) : correct_(correct) {}
  Vector6 V0;
  Matrix3 I = Vector3(1.0, 2.0, 3.5).asDiagonal();
  void Derivative(double, const VectorX& x, VectorX& dx) override {
    const Vector6 V = V0 + x.segment<6>(6);
    const Vector3 v = V.head<3>(), w = V.tail<3>();
    dx.segment<6>(0) = V;
    if (!correct_) {
      // Undo the integrator's dexp^-1 correction: naive xi = h sum b_i V_i (2nd order).
      dx.segment<6>(0) = Uncorrect(x.segment<6>(0), V);
    }
    dx.segment<3>(6) = -w.cross(v);
    dx.segment<3>(9) = I.inverse() * (-w.cross(I * w));
  }
  // Returns y with LocalRate(xi, y) == V (solved by fixed-point iteration).
  static Vector6 Uncorrect(const Vector6& xi, const Vector6& V) {
    Vector6 y = V;
    for (int it = 0; it < 50; ++it) y += V - plant::LocalRate(PoseChart::kSe3, xi, y);
    return y;
  }
  bool correct_;
};

struct Pose6 {
  Matrix3 R;
  Vector3 p;
};

Pose6 Simulate(bool correct, double h, double T) {
  FreeBody body(correct);
  LieRk4 rk(12, {PoseBlock{0, PoseChart::kSe3}});
  Pose6 X{Matrix3::Identity(), Vector3::Zero()};
  Vector6 V;
  V << 0.3, -0.2, 0.5, 1.5, -0.8, 2.0;
  const int steps = static_cast<int>(std::lround(T / h));
  for (int k = 0; k < steps; ++k) {
    body.V0 = V;
    rk.Step(body, k * h, h);
    const VectorX& inc = rk.increment();
    Matrix3 dR;
    Vector3 dp;
    plant::PoseExp(PoseChart::kSe3, inc.segment<6>(0), &dR, &dp);
    X.p = X.p + X.R * dp;
    X.R = X.R * dR;
    V += inc.segment<6>(6);
  }
  return X;
}

double PoseError(const Pose6& a, const Pose6& b) {
  const Eigen::AngleAxisd aa(Matrix3(a.R.transpose() * b.R));
  return std::abs(aa.angle()) + (a.p - b.p).norm();
}

TEST(Integrator, RigidBodyRotationIsFourthOrder) {
  const double T = 2.0;
  const Pose6 ref = Simulate(true, 1.0 / 6400.0, T);
  double prev = 0.0;
  for (double h : {1.0 / 50.0, 1.0 / 100.0, 1.0 / 200.0}) {
    const double e = PoseError(Simulate(true, h, T), ref);
    if (prev > 0.0) {
      const double ratio = prev / e;
      EXPECT_GT(ratio, 13.0) << "h = " << h;
      EXPECT_LT(ratio, 19.0) << "h = " << h;
    }
    prev = e;
  }
}

TEST(Integrator, WithoutDexpCorrectionOnlySecondOrder) {
  // What the correction buys: the naive Lie-group update xi = h sum b_i V_i is 2nd order.
  const double T = 2.0;
  const Pose6 ref = Simulate(true, 1.0 / 6400.0, T);
  const double e1 = PoseError(Simulate(false, 1.0 / 100.0, T), ref);
  const double e2 = PoseError(Simulate(false, 1.0 / 200.0, T), ref);
  EXPECT_GT(e1 / e2, 3.0);
  EXPECT_LT(e1 / e2, 6.0);
}

TEST(Integrator, LocalRateMatchesFiniteDifferenceOfExp) {
  // d/dt (X0 exp(xi(t))) = X exp(xi) V with xi_dot = LocalRate(xi, V): check by differentiating
  // X(t) = exp(xi + t xi_dot) numerically and comparing the body twist with V.
  // The series is truncated after ad^4 (the next term is ad^6 / 30240): exact enough for the
  // small xi = O(h V) of an RK step, so check at |xi| ~ 0.1.
  Vector6 xi, V;
  xi << 0.02, -0.01, 0.03, 0.04, -0.05, 0.06;
  V << 1.0, 0.5, -0.3, 0.2, 0.7, -0.4;
  for (PoseChart chart : {PoseChart::kSe3, PoseChart::kSo3R3}) {
    const Vector6 rate = plant::LocalRate(chart, xi, V);
    const double eps = 1e-6;
    Matrix3 Rp, Rm;
    Vector3 pp, pm;
    plant::PoseExp(chart, xi + eps * rate, &Rp, &pp);
    plant::PoseExp(chart, xi - eps * rate, &Rm, &pm);
    Matrix3 R0;
    Vector3 p0;
    plant::PoseExp(chart, xi, &R0, &p0);
    const Matrix3 Rdot = (Rp - Rm) / (2 * eps);
    const Vector3 pdot = (pp - pm) / (2 * eps);
    const Matrix3 W = R0.transpose() * Rdot;  // [omega]x
    const Vector3 w(W(2, 1), W(0, 2), W(1, 0));
    const Vector3 v = R0.transpose() * pdot;
    EXPECT_NEAR((w - V.tail<3>()).norm(), 0.0, 1e-9);
    EXPECT_NEAR((v - V.head<3>()).norm(), 0.0, 1e-9);
  }
}

// The full plant (built-in floating robot, friction off): error of q and v against a fine
// reference, as the number of RK4 substeps per control tick doubles.
TEST(Integrator, PlantConvergesAtFourthOrder) {
  const Robot robot = LoadBuiltinRobot();
  auto run = [&](int substeps) {
    PlantOptions options;
    options.control_rate = 4000.0;
    options.substeps = substeps;
    options.integrator =
        PlantIntegrator::kRk4;  // RK4 of the whole system (multirate: accuracy test)
    options.friction = false;
    Plant plant(robot, options);
    PlantState s = plant.RestState(robot.q_home);
    s.v.head<6>() << 0.05, 0.02, -0.03, 0.3, -0.2, 0.25;
    for (int j = 0; j < 7; ++j) s.v[6 + j] = 0.3 - 0.1 * j;
    s.theta[3] += 0.002;  // excite the springs
    plant.Reset(s);
    Command cmd;
    cmd.Resize(7);
    for (int k = 0; k < 200; ++k) {  // 0.05 s
      cmd.u.setConstant(2.0 * std::sin(10.0 * plant.time()));
      EXPECT_EQ(plant.Step(cmd), PlantStatus::kOk);
    }
    return plant.state();
  };
  const PlantState ref = run(128);
  const Model& model = robot.model;
  auto error = [&](const PlantState& s) {
    VectorX dq(model.nv);
    Difference(model, ref.q, s.q, dq);
    return dq.norm() + 1e-2 * (s.v - ref.v).norm() + (s.theta - ref.theta).norm() +
           1e-2 * (s.dtheta - ref.dtheta).norm();
  };
  // Substeps 4, 8, 16 = RK4 at 16, 32, 64 kHz: the stiffest joint mode (omega ~ 3200 rad/s) has
  // omega h = 0.2 ... 0.05, inside the asymptotic range (at 8 kHz, omega h = 0.4, it is not yet).
  const double e4 = error(run(4));
  const double e8 = error(run(8));
  const double e16 = error(run(16));
  EXPECT_GT(e4 / e8, 12.0);
  EXPECT_LT(e4 / e8, 20.0);
  EXPECT_GT(e8 / e16, 12.0);
  EXPECT_LT(e8 / e16, 20.0);
}

// The plant composes its floating base's stages with Integrate and its pose block with
// kBaseChart: both must be the same exponential, else the dexp^-1 correction is wrong.
TEST(Integrator, BaseChartIsTheChartOfIntegrate) {
  const Robot robot = LoadBuiltinRobot();
  const Model& model = robot.model;
  ASSERT_TRUE(model.floating());
  VectorX q = model.Neutral();
  q.head<3>() << 0.5, -1.0, 2.0;
  const Quaternion quat0(Eigen::AngleAxisd(0.7, Vector3(1.0, 2.0, -0.5).normalized()));
  q.segment<4>(3) = quat0.coeffs();
  VectorX dv = VectorX::Zero(model.nv);
  dv.head<6>() << 0.3, -0.2, 0.1, 0.4, 0.5, -0.6;
  VectorX q1(model.nq);
  Integrate(model, q, dv, q1);
  Matrix3 dR;
  Vector3 dp;
  plant::PoseExp(plant::kBaseChart, dv.head<6>(), &dR, &dp);
  const Matrix3 R0 = quat0.toRotationMatrix();
  const Matrix3 R1 = Quaternion(q1[6], q1[3], q1[4], q1[5]).toRotationMatrix();
  EXPECT_LT((R1 - R0 * dR).norm(), 1e-12);
  EXPECT_LT((q1.head<3>() - (q.head<3>() + R0 * dp)).norm(), 1e-12);
  // The other chart differs at this twist, so the test can tell them apart.
  plant::PoseExp(PoseChart::kSo3R3, dv.head<6>(), &dR, &dp);
  EXPECT_GT((q1.head<3>() - (q.head<3>() + R0 * dp)).norm(), 1e-3);
}

}  // namespace
}  // namespace orbitank
