// Internal cross-checks of the rigid-body algorithms: algorithms against each other, against
// finite differences and against invariants (momentum, energy), on the iiwa-like model and on
// random trees (fixed seeds).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"
#include "testing/random_model.hpp"

namespace orbitank {
namespace {

using testing::MakeIiwaLikeModel;
using testing::MakeRandomModel;
using testing::RandomConfiguration;
using testing::RandomModelOptions;
using testing::RandomVector;

double RelErr(const MatrixX& a, const MatrixX& b) {
  const double scale = std::max(b.norm(), 1e-12);
  return (a - b).norm() / scale;
}

std::vector<Model> TestModels() {
  std::vector<Model> models;
  models.push_back(LoadBuiltinRobot(BaseType::kFloating).model);
  models.push_back(LoadBuiltinRobot(BaseType::kFixed).model);
  models.push_back(MakeIiwaLikeModel(BaseType::kFloating));
  models.push_back(MakeIiwaLikeModel(BaseType::kFixed));
  for (std::uint32_t seed = 1; seed <= 6; ++seed) {
    RandomModelOptions opt;
    opt.njoints = 3 + static_cast<int>(seed % 5) * 2;
    opt.base = seed % 2 == 0 ? BaseType::kFixed : BaseType::kFloating;
    models.push_back(MakeRandomModel(seed, opt));
  }
  return models;
}

/// [linear; angular] velocity of a frame from a central difference of poses along q (+) t v.
Vector6 FrameVelocityFd(const Model& model, Data& data, const VectorX& q, const VectorX& v, int frame,
                        double eps) {
  VectorX qp(model.nq);
  VectorX qm(model.nq);
  Integrate(model, q, eps * v, qp);
  Integrate(model, q, -eps * v, qm);
  ForwardKinematics(model, data, qp);
  const Isometry3 Xp = data.X_WF[static_cast<std::size_t>(frame)];
  ForwardKinematics(model, data, qm);
  const Isometry3 Xm = data.X_WF[static_cast<std::size_t>(frame)];
  Vector6 out;
  out.head<3>() = (Xp.translation() - Xm.translation()) / (2.0 * eps);
  const Eigen::AngleAxisd aa(Matrix3(Xp.linear() * Xm.linear().transpose()));
  out.tail<3>() = aa.angle() * aa.axis() / (2.0 * eps);
  return out;
}

TEST(DynamicsConsistency, ForwardDynamicsMatchesMassMatrixSolve) {
  std::mt19937 rng(11);
  for (const Model& model : TestModels()) {
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorX q = RandomConfiguration(model, rng);
      const VectorX v = RandomVector(model.nv, rng, 1.0);
      const VectorX tau = RandomVector(model.nv, rng, 10.0);
      const MatrixX M = Crba(model, data, q);
      const VectorX nle = NonLinearEffects(model, data, q, v);
      const VectorX ddq_ref = M.llt().solve(tau - nle);
      const VectorX ddq = ForwardDynamics(model, data, q, v, tau);
      EXPECT_LT(RelErr(ddq, ddq_ref), 1e-10) << model.name;
      const VectorX ddq_aba = ForwardDynamicsAba(model, data, q, v, tau);
      EXPECT_LT(RelErr(ddq_aba, ddq_ref), 1e-10) << model.name << " (ABA)";
      const VectorX ddq_crba = ForwardDynamicsCrba(model, data, q, v, tau);
      EXPECT_LT(RelErr(ddq_crba, ddq_ref), 1e-10) << model.name << " (CRBA + LTDL)";
      // M symmetric positive definite
      EXPECT_LT(RelErr(M, M.transpose()), 1e-15) << model.name;
      EXPECT_EQ(M.llt().info(), Eigen::Success) << model.name;
    }
  }
}

TEST(DynamicsConsistency, RneaEqualsMassMatrixTimesAccelerationPlusBias) {
  std::mt19937 rng(12);
  for (const Model& model : TestModels()) {
    Data data(model);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorX q = RandomConfiguration(model, rng);
      const VectorX v = RandomVector(model.nv, rng, 1.0);
      const VectorX a = RandomVector(model.nv, rng, 2.0);
      const MatrixX M = Crba(model, data, q);
      const VectorX nle = NonLinearEffects(model, data, q, v);
      const VectorX tau = Rnea(model, data, q, v, a);
      EXPECT_LT(RelErr(tau, M * a + nle), 1e-12) << model.name;
      // The columns of M are the RNEA response to unit accelerations without bias.
      Model no_gravity = model;
      no_gravity.gravity.setZero();
      Data d2(no_gravity);
      const VectorX zero = VectorX::Zero(model.nv);
      for (int c = 0; c < model.nv; ++c) {
        const VectorX col = Rnea(no_gravity, d2, q, zero, VectorX::Unit(model.nv, c));
        EXPECT_LT(RelErr(col, M.col(c)), 1e-12) << model.name << " column " << c;
      }
    }
  }
}

TEST(DynamicsConsistency, KineticEnergyIsHalfVMv) {
  std::mt19937 rng(13);
  for (const Model& model : TestModels()) {
    Data data(model);
    const VectorX q = RandomConfiguration(model, rng);
    const VectorX v = RandomVector(model.nv, rng, 1.0);
    const MatrixX M = Crba(model, data, q);
    ComputeMomentumAndEnergy(model, data, q, v);
    EXPECT_NEAR(data.kinetic_energy, 0.5 * v.dot(M * v), 1e-12 * std::abs(v.dot(M * v))) << model.name;
    double mass = 0.0;
    for (const BodyInertia& b : model.inertia) mass += b.mass;
    EXPECT_NEAR(data.mass_total, mass, 1e-12 * mass);
    if (model.floating()) {
      // The base rows of M_s v are the total momentum expressed in B about the base origin.
      const Vector6 hB = (M * v).head<6>();
      const Matrix3 R = data.X_WB[0].linear();
      const Vector3 p = data.X_WB[0].translation();
      const Vector3 lin = R * hB.head<3>();
      const Vector3 ang = R * hB.tail<3>() + p.cross(lin);
      EXPECT_LT((data.h_W.head<3>() - lin).norm(), 1e-12 * (1.0 + lin.norm())) << model.name;
      EXPECT_LT((data.h_W.tail<3>() - ang).norm(), 1e-12 * (1.0 + ang.norm())) << model.name;
      // Gravity: the base rows of g are -mass_total * R^T g (force), and the COM moment.
      Model g_only = model;
      Data dg(g_only);
      const VectorX g = NonLinearEffects(g_only, dg, q, VectorX::Zero(model.nv));
      const Vector3 f_expect = -data.mass_total * (R.transpose() * model.gravity);
      EXPECT_LT((g.head<3>() - f_expect).norm(), 1e-10 * (1.0 + f_expect.norm())) << model.name;
      const Vector3 c_B = R.transpose() * (data.com_W - p);
      EXPECT_LT((g.segment<3>(3) - c_B.cross(f_expect)).norm(), 1e-10 * (1.0 + f_expect.norm()));
    }
  }
}

TEST(DynamicsConsistency, FrameJacobianMatchesFiniteDifferences) {
  std::mt19937 rng(14);
  for (const Model& model : TestModels()) {
    Data data(model);
    Matrix6X J(6, model.nv);
    Matrix6X J_local(6, model.nv);
    for (int trial = 0; trial < 3; ++trial) {
      const VectorX q = RandomConfiguration(model, rng);
      ForwardKinematics(model, data, q);
      const Matrix3 R_WF = data.X_WF[0].linear();
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      FrameJacobian(model, data, 0, ReferenceFrame::kLocal, J_local);
      for (int c = 0; c < model.nv; ++c) {
        const VectorX e = VectorX::Unit(model.nv, c);
        const Vector6 fd = FrameVelocityFd(model, data, q, e, 0, 1e-6);
        EXPECT_LT((J.col(c) - fd).norm(), 1e-7 * (1.0 + fd.norm())) << model.name << " col " << c;
        Vector6 loc;
        loc << R_WF.transpose() * J.col(c).head<3>(), R_WF.transpose() * J.col(c).tail<3>();
        EXPECT_LT((J_local.col(c) - loc).norm(), 1e-14 * (1.0 + loc.norm()));
      }
    }
  }
}

TEST(DynamicsConsistency, JdotVMatchesFiniteDifferences) {
  std::mt19937 rng(15);
  for (const Model& model : TestModels()) {
    Data data(model);
    Matrix6X J(6, model.nv);
    for (int trial = 0; trial < 3; ++trial) {
      const VectorX q = RandomConfiguration(model, rng);
      const VectorX v = RandomVector(model.nv, rng, 1.0);
      // d/dt (J(q(t)) v) at constant v, q(t) = q (+) t v: the classical acceleration for a = 0.
      const double eps = 1e-6;
      VectorX qp(model.nq);
      VectorX qm(model.nq);
      Integrate(model, q, eps * v, qp);
      Integrate(model, q, -eps * v, qm);
      ForwardKinematics(model, data, qp);
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      const Vector6 Vp = J * v;
      ForwardKinematics(model, data, qm);
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      const Vector6 Vm = J * v;
      const Vector6 fd = (Vp - Vm) / (2.0 * eps);
      ForwardKinematics(model, data, q, v);
      const Vector6 jdv = FrameJdotV(model, data, 0, ReferenceFrame::kWorld);
      EXPECT_LT((jdv - fd).norm(), 1e-6 * (1.0 + fd.norm())) << model.name;
      const Vector6 jdv_local = FrameJdotV(model, data, 0, ReferenceFrame::kLocal);
      const Matrix3 R = data.X_WF[0].linear();
      EXPECT_LT((jdv_local.head<3>() - R.transpose() * jdv.head<3>()).norm(), 1e-12 * (1.0 + jdv.norm()));
      EXPECT_LT((jdv_local.tail<3>() - R.transpose() * jdv.tail<3>()).norm(), 1e-12 * (1.0 + jdv.norm()));
      // And the classical acceleration for a nonzero a is J a + Jdot v: check with Rnea-free FD of
      // velocities along the true motion q(t), v(t) = v + t a.
      const VectorX a = RandomVector(model.nv, rng, 1.0);
      const double h = 1e-6;
      Integrate(model, q, h * v + 0.5 * h * h * a, qp);
      Integrate(model, q, -h * v + 0.5 * h * h * a, qm);
      ForwardKinematics(model, data, qp);
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      const Vector6 Vp2 = J * (v + h * a);
      ForwardKinematics(model, data, qm);
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      const Vector6 Vm2 = J * (v - h * a);
      ForwardKinematics(model, data, q);
      FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J);
      const Vector6 expect = J * a + jdv;
      EXPECT_LT(((Vp2 - Vm2) / (2.0 * h) - expect).norm(), 1e-5 * (1.0 + expect.norm())) << model.name;
    }
  }
}

TEST(DynamicsConsistency, IntegrateDifferenceRoundTrip) {
  std::mt19937 rng(16);
  for (const Model& model : TestModels()) {
    for (int trial = 0; trial < 10; ++trial) {
      const VectorX q0 = RandomConfiguration(model, rng);
      const VectorX q1 = RandomConfiguration(model, rng);
      VectorX dv(model.nv);
      Difference(model, q0, q1, dv);
      VectorX q1b(model.nq);
      Integrate(model, q0, dv, q1b);
      if (model.floating()) {
        EXPECT_NEAR(q1b.segment<4>(3).norm(), 1.0, 1e-14);
        // same rotation (quaternion up to sign) and position
        EXPECT_NEAR(std::abs(q1b.segment<4>(3).dot(q1.segment<4>(3))), 1.0, 1e-12);
        EXPECT_LT((q1b.head<3>() - q1.head<3>()).norm(), 1e-12);
      }
      EXPECT_LT((q1b.tail(model.njoints) - q1.tail(model.njoints)).norm(), 1e-12);
      // Difference of Integrate gives the twist back (|w| < pi).
      VectorX small = RandomVector(model.nv, rng, 0.8);
      Integrate(model, q0, small, q1b);
      Difference(model, q0, q1b, dv);
      EXPECT_LT((dv - small).norm(), 1e-12) << model.name;
      // Aliasing q_out = q is allowed.
      VectorX qa = q0;
      Integrate(model, qa, small, qa);
      EXPECT_LT((qa - q1b).norm(), 1e-15);
    }
    // Small-angle branches agree with the exact exp/log.
    const VectorX q0 = RandomConfiguration(model, rng);
    VectorX tiny = RandomVector(model.nv, rng, 1e-9);
    VectorX q1(model.nq);
    VectorX dv(model.nv);
    Integrate(model, q0, tiny, q1);
    Difference(model, q0, q1, dv);
    EXPECT_LT((dv - tiny).norm(), 1e-15);
  }
}

TEST(DynamicsConsistency, IntegrateMovesBaseAlongBodyTwist) {
  // Constant body twist for time 1 is X exp(twist): compare with many tiny Euler steps on R, p.
  const Model model = MakeIiwaLikeModel(BaseType::kFloating);
  std::mt19937 rng(17);
  const VectorX q0 = RandomConfiguration(model, rng);
  VectorX dv = RandomVector(model.nv, rng, 1.0);
  VectorX q1(model.nq);
  Integrate(model, q0, dv, q1);
  Matrix3 R = Eigen::Map<const Quaternion>(q0.data() + 3).toRotationMatrix();
  Vector3 p = q0.head<3>();
  const int steps = 200000;
  const double h = 1.0 / steps;
  for (int s = 0; s < steps; ++s) {
    // midpoint update of pdot = R v, Rdot = R [w]
    const Matrix3 Rm = R * Eigen::AngleAxisd(0.5 * h * dv.segment<3>(3).norm(), dv.segment<3>(3).normalized()).toRotationMatrix();
    p += h * (Rm * dv.head<3>());
    R = R * Eigen::AngleAxisd(h * dv.segment<3>(3).norm(), dv.segment<3>(3).normalized()).toRotationMatrix();
  }
  const Matrix3 R1 = Eigen::Map<const Quaternion>(q1.data() + 3).toRotationMatrix();
  EXPECT_LT((R1 - R).norm(), 1e-9);
  EXPECT_LT((q1.head<3>() - p).norm(), 1e-9);
}

/// se(3) bracket of body twists [lin; ang]: the motion cross product a x b.
Vector6 Ad(const Vector6& a, const Vector6& b) {
  Vector6 out;
  out.head<3>() = a.tail<3>().cross(b.head<3>()) + a.head<3>().cross(b.tail<3>());
  out.tail<3>() = a.tail<3>().cross(b.tail<3>());
  return out;
}

/// Runge-Kutta-Munthe-Kaas: the stage velocity xi at q (+) Theta becomes the increment rate
/// dexp^-1 of the base part, truncated after the terms that fourth order needs.
VectorX DexpInv(const Model& model, const VectorX& theta, const VectorX& xi) {
  VectorX out = xi;
  if (model.floating()) {
    const Vector6 t = theta.head<6>();
    const Vector6 x = xi.head<6>();
    const Vector6 c1 = Ad(t, x);
    out.head<6>() = x + 0.5 * c1 + Ad(t, c1) / 12.0;
  }
  return out;
}

/// One RK4 (RKMK) step on the group: stages move q along Integrate, velocities add.
void Rk4Step(const Model& model, Data& data, VectorX& q, VectorX& v, double dt, const VectorX& tau) {
  const int nq = model.nq;
  VectorX qs(nq);
  const VectorX k1v = ForwardDynamics(model, data, q, v, tau);
  const VectorX k1q = v;
  VectorX theta = 0.5 * dt * k1q;
  Integrate(model, q, theta, qs);
  const VectorX v2 = v + 0.5 * dt * k1v;
  const VectorX k2q = DexpInv(model, theta, v2);
  const VectorX k2v = ForwardDynamics(model, data, qs, v2, tau);
  theta = 0.5 * dt * k2q;
  Integrate(model, q, theta, qs);
  const VectorX v3 = v + 0.5 * dt * k2v;
  const VectorX k3q = DexpInv(model, theta, v3);
  const VectorX k3v = ForwardDynamics(model, data, qs, v3, tau);
  theta = dt * k3q;
  Integrate(model, q, theta, qs);
  const VectorX v4 = v + dt * k3v;
  const VectorX k4q = DexpInv(model, theta, v4);
  const VectorX k4v = ForwardDynamics(model, data, qs, v4, tau);
  VectorX qn(nq);
  Integrate(model, q, dt / 6.0 * (k1q + 2.0 * k2q + 2.0 * k3q + k4q), qn);
  q = qn;
  v += dt / 6.0 * (k1v + 2.0 * k2v + 2.0 * k3v + k4v);
}

TEST(DynamicsConsistency, MomentumConservedWithoutTorqueAndGravity) {
  std::vector<Model> models;
  models.push_back(LoadBuiltinRobot(BaseType::kFloating).model);
  models.push_back(MakeIiwaLikeModel(BaseType::kFloating));
  RandomModelOptions opt;
  opt.gravity = false;
  opt.njoints = 6;
  models.push_back(MakeRandomModel(21, opt));
  for (const Model& model : models) {
    ASSERT_TRUE(model.gravity.isZero());
    Data data(model);
    std::mt19937 rng(22);
    VectorX q = RandomConfiguration(model, rng);
    VectorX v = RandomVector(model.nv, rng, 0.5);
    const VectorX tau = VectorX::Zero(model.nv);
    ComputeMomentumAndEnergy(model, data, q, v);
    const Vector6 h0 = data.h_W;
    const double e0 = data.kinetic_energy;
    const double dt = 1e-3;
    double max_drift = 0.0;
    for (int step = 0; step < 10000; ++step) {  // 10 s
      Rk4Step(model, data, q, v, dt, tau);
      if (step % 100 == 99) {
        ComputeMomentumAndEnergy(model, data, q, v);
        max_drift = std::max(max_drift, (data.h_W - h0).norm() / h0.norm());
      }
    }
    RecordProperty("max_relative_momentum_drift_" + model.name, [&] { char buf[32]; std::snprintf(buf, sizeof buf, "%.3e", max_drift); return std::string(buf); }());
    EXPECT_LE(max_drift, 1e-9) << model.name;
    EXPECT_NEAR(data.kinetic_energy, e0, 1e-6 * e0) << model.name;
  }
}

TEST(DynamicsConsistency, GeneralizedJacobianPredictsZeroMomentumTcpVelocity) {
  const Model model = LoadBuiltinRobot(BaseType::kFloating).model;
  Data data(model);
  std::mt19937 rng(23);
  const int n = model.njoints;
  Matrix6X J(6, model.nv);
  for (int trial = 0; trial < 5; ++trial) {
    VectorX q = RandomConfiguration(model, rng);
    const VectorX qdot = RandomVector(n, rng, 0.5);
    Crba(model, data, q);
    ForwardKinematics(model, data, q);
    ComputeReducedDynamics(model, data, model.tcp_frame, VectorX());
    const MatrixX M = data.M;
    const Matrix6X J_gen = data.J_gen;
    // Base velocity of the zero-momentum motion: v_b = -M_b^-1 M_c qdot.
    VectorX v(model.nv);
    v.tail(n) = qdot;
    v.head<6>() = -M.topLeftCorner<6, 6>().llt().solve(M.topRightCorner(6, n) * qdot);
    ComputeMomentumAndEnergy(model, data, q, v);
    EXPECT_LT(data.h_W.norm(), 1e-12 * (M * v).norm() + 1e-14);
    const Vector6 predicted = J_gen * qdot;
    const Vector6 fd = FrameVelocityFd(model, data, q, v, model.tcp_frame, 1e-6);
    EXPECT_LT((predicted - fd).norm(), 1e-7 * (1.0 + fd.norm()));
    // And along the free-floating motion itself (zero torque): momentum stays 0 and the
    // prediction holds after 0.5 s of integration.
    for (int step = 0; step < 500; ++step) Rk4Step(model, data, q, v, 1e-3, VectorX::Zero(model.nv));
    ComputeMomentumAndEnergy(model, data, q, v);
    EXPECT_LT(data.h_W.norm(), 1e-10 * (1.0 + v.norm()));
    Crba(model, data, q);
    ForwardKinematics(model, data, q);
    ComputeReducedDynamics(model, data, model.tcp_frame, VectorX());
    FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
    EXPECT_LT((data.J_gen * v.tail(n) - J * v).norm(), 1e-9 * (1.0 + (J * v).norm()));
  }
}

TEST(DynamicsConsistency, ReducedDynamicsIdentityAndDefinitions) {
  std::vector<Model> models;
  models.push_back(LoadBuiltinRobot(BaseType::kFloating).model);
  models.push_back(MakeIiwaLikeModel(BaseType::kFloating));
  RandomModelOptions opt;
  opt.njoints = 9;
  models.push_back(MakeRandomModel(31, opt));
  std::mt19937 rng(24);
  for (const Model& model : models) {
    Data data(model);
    const int n = model.njoints;
    Matrix6X J(6, model.nv);
    for (int trial = 0; trial < 5; ++trial) {
      const VectorX q = RandomConfiguration(model, rng);
      const MatrixX M = Crba(model, data, q);
      ForwardKinematics(model, data, q);
      FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
      const VectorX extra = (trial == 0) ? VectorX() : VectorX(RandomVector(n, rng, 1.0).cwiseAbs());
      ComputeReducedDynamics(model, data, model.tcp_frame, extra);
      const Matrix6 Mb = M.topLeftCorner<6, 6>();
      const MatrixX Mc = M.topRightCorner(6, n);
      MatrixX Marm = M.bottomRightCorner(n, n);
      if (extra.size() == n) Marm.diagonal() += extra;
      // (22) by a direct inverse
      const MatrixX Msig = Marm - Mc.transpose() * Mb.inverse() * Mc;
      EXPECT_LT(RelErr(data.M_sigma, Msig), 1e-12);
      const Matrix6X Jb = J.leftCols<6>();
      const Matrix6X Jm = J.rightCols(n);
      EXPECT_LT(RelErr(data.J_gen, Jm - Jb * Mb.inverse() * Mc), 1e-12);
      // (24)
      const Matrix6 inv_lambda = data.J_gen * Msig.inverse() * data.J_gen.transpose();
      EXPECT_LT(RelErr(data.Lambda_sigma, inv_lambda.inverse()), 1e-9);
      if (extra.size() == 0) {
        // J M_s^-1 J^T = J_gen M_sigma^-1 J_gen^T + J_b M_b^-1 J_b^T
        const Matrix6 lhs = J * M.inverse() * J.transpose();
        const Matrix6 rhs = inv_lambda + Jb * Mb.inverse() * Jb.transpose();
        EXPECT_LT(RelErr(lhs, rhs), 1e-10);
      }
    }
  }
}

TEST(DynamicsConsistency, NoAllocationAfterDataConstruction) {
  for (const Model& model : TestModels()) {
    Data data(model);
    std::mt19937 rng(25);
    const VectorX q = RandomConfiguration(model, rng);
    const VectorX v = RandomVector(model.nv, rng, 1.0);
    const VectorX a = RandomVector(model.nv, rng, 1.0);
    const VectorX extra = VectorX::Ones(model.njoints);
    const VectorX empty;
    Matrix6X J(6, model.nv);
    VectorX q_out(model.nq);
    VectorX dv(model.nv);
    Vector6 sink = Vector6::Zero();
    const auto expect_none = [&](const char* what, auto&& fn) {
      testing::AllocationCounter counter;
      fn();
      EXPECT_EQ(counter.count(), 0u) << what << " allocated on " << model.name;
    };
    expect_none("ForwardKinematics(q)", [&] { ForwardKinematics(model, data, q); });
    expect_none("ForwardKinematics(q,v)", [&] { ForwardKinematics(model, data, q, v); });
    expect_none("FrameJacobian", [&] { FrameJacobian(model, data, 0, ReferenceFrame::kWorld, J); });
    expect_none("FrameJacobian local", [&] { FrameJacobian(model, data, 0, ReferenceFrame::kLocal, J); });
    expect_none("FrameJdotV", [&] { sink += FrameJdotV(model, data, 0, ReferenceFrame::kWorld); });
    expect_none("Crba", [&] { Crba(model, data, q); });
    expect_none("NonLinearEffects", [&] { NonLinearEffects(model, data, q, v); });
    expect_none("Rnea", [&] { Rnea(model, data, q, v, a); });
    expect_none("ForwardDynamics", [&] { ForwardDynamics(model, data, q, v, a); });
    expect_none("ForwardDynamicsAba", [&] { ForwardDynamicsAba(model, data, q, v, a); });
    expect_none("ForwardDynamicsCrba", [&] { ForwardDynamicsCrba(model, data, q, v, a); });
    expect_none("ComputeMomentumAndEnergy", [&] { ComputeMomentumAndEnergy(model, data, q, v); });
    expect_none("ComputeReducedDynamics", [&] { ComputeReducedDynamics(model, data, 0, extra); });
    expect_none("ComputeReducedDynamics(empty)", [&] { ComputeReducedDynamics(model, data, 0, empty); });
    expect_none("Integrate", [&] { Integrate(model, q, v, q_out); });
    expect_none("Difference", [&] { Difference(model, q, q_out, dv); });
    expect_none("NormalizeConfiguration", [&] { NormalizeConfiguration(model, q_out); });
    EXPECT_TRUE(sink.allFinite());
  }
}

}  // namespace
}  // namespace orbitank
