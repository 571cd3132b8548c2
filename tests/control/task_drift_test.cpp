// TaskDrift (control/task_drift.hpp): the TCP drift acceleration x_dd0 at zero joint torque and
// Phi = -Lambda x_dd0 of (20)/(26)/(27)/(36), checked against
//  (a) independent engines: our ABA forward dynamics (B_theta = 0) and MuJoCo with B_theta as armature,
//  (b) finite differences of the TCP twist J v along a simulated tau = 0 trajectory,
//  (c) the operational-space identity F = Lambda (x_dd - x_dd0) for tau = J^T F (+ N tau_n),
//  (d) zero at v = 0 (also with gravity in the model: gravity is excluded),
//  (e) no heap allocation,
// on the built-in robot (floating and fixed), the iiwa-like model and random trees; fixed seeds.
#include "orbitank/control/task_drift.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <string>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/malloc_counter.hpp"
#include "testing/mujoco_bridge.hpp"
#include "testing/random_model.hpp"

namespace orbitank {
namespace {

using testing::RandomConfiguration;
using testing::RandomVector;

Model GravityFree(Model m) {
  m.gravity.setZero();
  return m;
}

struct Case {
  std::string name;
  Model model;
};

std::vector<Case> Cases() {
  std::vector<Case> cases;
  cases.push_back({"builtin floating", LoadBuiltinRobot(BaseType::kFloating).model});
  cases.push_back({"builtin fixed (gravity)", LoadBuiltinRobot(BaseType::kFixed).model});
  cases.push_back({"iiwa-like floating", testing::MakeIiwaLikeModel(BaseType::kFloating)});
  for (std::uint32_t seed = 11; seed <= 14; ++seed) {
    testing::RandomModelOptions opt;
    opt.njoints = 4 + static_cast<int>(seed % 3);
    opt.base = seed % 4 == 3 ? BaseType::kFixed : BaseType::kFloating;
    cases.push_back({"random tree " + std::to_string(seed), testing::MakeRandomModel(seed, opt)});
  }
  testing::RandomModelOptions chain;  // unbranched, 7 joints: a full-rank TCP Jacobian for (c)
  chain.njoints = 7;
  chain.branch_probability = 0.0;
  cases.push_back({"random chain 21", testing::MakeRandomModel(21, chain)});
  return cases;
}

/// Joints on the path from the TCP body to the base (a branched tree may leave fewer than 6).
int PathDofs(const Model& m, int frame) {
  int k = 0;
  for (int b = m.frames[static_cast<std::size_t>(frame)].body; b > 0; b = m.parent[static_cast<std::size_t>(b)]) ++k;
  return k;
}

int Tcp(const Model& m) { return m.tcp_frame >= 0 ? m.tcp_frame : m.FrameIndex("tcp"); }

VectorX RandomBTheta(int n, std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.1, 2.0);
  VectorX b(n);
  for (int j = 0; j < n; ++j) b[j] = u(rng);
  return b;
}

/// v with the base twist that gives zero total momentum: v_base = -M_b^-1 M_c q_dot.
VectorX ZeroMomentumVelocity(const Model& model, Data& data, const VectorX& q, const VectorX& qdot) {
  const int n = model.njoints;
  VectorX v = VectorX::Zero(model.nv);
  v.tail(n) = qdot;
  if (!model.floating()) return v;
  const MatrixX& M = Crba(model, data, q);
  v.head<6>() = -M.topLeftCorner<6, 6>().llt().solve(M.topRightCorner(6, n) * qdot);
  return v;
}

/// Reference v_dot of M' v_dot + C v = [0; tau] (gravity-free model), M' = M_s + diag(0, B_theta),
/// by a dense LDLT (locked: the arm on a held base, v_base = 0 and base rows zero).
VectorX ReferenceAcceleration(const Model& model_ng, Data& data, const VectorX& q, const VectorX& v,
                              const VectorX& b_theta, const VectorX& tau_joint, bool locked) {
  const int n = model_ng.njoints;
  MatrixX M = Crba(model_ng, data, q);
  M.diagonal().tail(n) += b_theta;
  const VectorX b = NonLinearEffects(model_ng, data, q, v);
  VectorX rhs = -b;
  rhs.tail(n) += tau_joint;
  VectorX vdot = VectorX::Zero(model_ng.nv);
  if (locked) {
    vdot.tail(n) = M.bottomRightCorner(n, n).ldlt().solve(rhs.tail(n));
  } else {
    vdot = M.ldlt().solve(rhs);
  }
  return vdot;
}

/// Classical TCP acceleration J v_dot + J_dot v (18), world-aligned.
Vector6 TcpAcceleration(const Model& model, Data& data, int frame, const VectorX& q, const VectorX& v,
                        const VectorX& vdot) {
  ForwardKinematics(model, data, q, v);
  Matrix6X J(6, model.nv);
  FrameJacobian(model, data, frame, ReferenceFrame::kWorld, J);
  return J * vdot + FrameJdotV(model, data, frame, ReferenceFrame::kWorld);
}

Vector6 TcpTwist(const Model& model, Data& data, int frame, const VectorX& q, const VectorX& v) {
  ForwardKinematics(model, data, q);
  Matrix6X J(6, model.nv);
  FrameJacobian(model, data, frame, ReferenceFrame::kWorld, J);
  return J * v;
}

double Scale(const Vector6& a) { return std::max(a.norm(), 1e-3); }

// --- (d) zero at rest, gravity excluded --------------------------------------------------------

TEST(TaskDrift, ZeroWhenVelocityIsZero) {
  std::mt19937 rng(1);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const VectorX bt = RandomBTheta(c.model.njoints, rng);
    for (CartesianLaw law : {CartesianLaw::kFloatingBase27, CartesianLaw::kFixedBaseP4_36}) {
      TaskDrift drift(c.model, Tcp(c.model), bt, law);
      const VectorX q = RandomConfiguration(c.model, rng);
      const Vector6& x = drift.Compute(q, VectorX::Zero(c.model.nv));
      EXPECT_TRUE(drift.ok());
      EXPECT_EQ(x.norm(), 0.0);
    }
  }
}

// --- (a) independent forward dynamics ----------------------------------------------------------

TEST(TaskDrift, MatchesAbaForwardDynamicsWithoutMotorInertia) {
  // B_theta = 0: x_dd0 = J ddq + J_dot v with ddq from the articulated-body algorithm (tau = 0),
  // which shares neither CRBA nor RNEA with TaskDrift. General momentum (random v) and the
  // zero-momentum state.
  std::mt19937 rng(2);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const Model m = GravityFree(c.model);
    Data data(m);
    const int f = Tcp(m);
    TaskDrift drift(c.model, f, VectorX::Zero(m.njoints), CartesianLaw::kFloatingBase27);
    for (int t = 0; t < 6; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v = t % 2 == 0 ? RandomVector(m.nv, rng, 1.0)
                                   : ZeroMomentumVelocity(m, data, q, RandomVector(m.njoints, rng, 1.0));
      if (t % 2 == 1 && m.floating()) {
        ComputeMomentumAndEnergy(m, data, q, v);
        ASSERT_LT(data.h_W.norm(), 1e-9) << "test setup: zero-momentum velocity";
      }
      const VectorX ddq = ForwardDynamics(m, data, q, v, VectorX::Zero(m.nv));
      const Vector6 ref = TcpAcceleration(m, data, f, q, v, ddq);
      const Vector6 x = drift.Compute(q, v);
      EXPECT_LT((x - ref).norm(), 1e-9 * Scale(ref)) << "trial " << t << "\n" << x.transpose() << "\n" << ref.transpose();
    }
  }
}

TEST(TaskDrift, ReusedMassMatrixGivesTheSameResult) {
  std::mt19937 rng(3);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    Data data(c.model);
    const VectorX bt = RandomBTheta(c.model.njoints, rng);
    for (CartesianLaw law : {CartesianLaw::kFloatingBase27, CartesianLaw::kFixedBaseP4_36}) {
      TaskDrift a(c.model, Tcp(c.model), bt, law);
      TaskDrift b(c.model, Tcp(c.model), bt, law);
      const VectorX q = RandomConfiguration(c.model, rng);
      const VectorX v = RandomVector(c.model.nv, rng, 1.0);
      Crba(c.model, data, q);  // the caller's model (with its gravity: M does not depend on it)
      const Vector6 xa = a.Compute(q, v);
      const Vector6 xb = b.Compute(q, v, data.M);
      EXPECT_EQ(xa, xb);
    }
  }
}

/// The controller-side terms at q: FK, CRBA, reduced dynamics (27), J_full, J_task M_task^-1.
struct ControllerTerms {
  ControllerTerms(const Model& model, int frame, const VectorX& bt, CartesianLaw law, const VectorX& q)
      : data(model), J_full(6, model.nv) {
    const int n = model.njoints;
    ForwardKinematics(model, data, q);
    Crba(model, data, q);
    FrameJacobian(model, data, frame, ReferenceFrame::kWorld, J_full);
    if (law == CartesianLaw::kFloatingBase27 || !model.floating()) {
      ComputeReducedDynamics(model, data, frame, bt);
      JMinv = data.J_gen * data.M_sigma.inverse();
    } else {
      MatrixX Ma = data.M.bottomRightCorner(n, n);
      Ma.diagonal() += bt;
      JMinv = J_full.rightCols(n) * Ma.inverse();
    }
  }
  Data data;
  Matrix6X J_full;
  Matrix6X JMinv;
};

TEST(TaskDrift, ReusedControllerFactorsGiveTheSameResult) {
  // Compute(data, v, J_full, J M^-1) (block-inverse formula, no factorization) against the
  // self-contained Compute (dense LLT of M'), both laws, general momentum.
  std::mt19937 rng(10);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const int f = Tcp(c.model);
    const VectorX bt = RandomBTheta(c.model.njoints, rng);
    for (CartesianLaw law : {CartesianLaw::kFloatingBase27, CartesianLaw::kFixedBaseP4_36}) {
      TaskDrift a(c.model, f, bt, law);
      TaskDrift b(c.model, f, bt, law);
      for (int t = 0; t < 3; ++t) {
        const VectorX q = RandomConfiguration(c.model, rng);
        const VectorX v = RandomVector(c.model.nv, rng, 1.0);
        ControllerTerms ct(c.model, f, bt, law, q);
        const Vector6 ref = a.Compute(q, v);
        const Vector6 x = b.Compute(ct.data, v, ct.J_full, ct.JMinv);
        EXPECT_TRUE(b.ok());
        EXPECT_LT((x - ref).norm(), 1e-10 * Scale(ref)) << "law " << static_cast<int>(law) << ", trial " << t;
      }
    }
  }
}

TEST(TaskDrift, FixedBaseP4EqualsTheArmOnAWeldedBase) {
  // P.4 on the floating model == the same arm on a fixed base at the current base pose (either
  // law), and the base twist in v is ignored.
  std::mt19937 rng(4);
  for (const Case& c : Cases()) {
    if (!c.model.floating()) continue;
    SCOPED_TRACE(c.name);
    const int n = c.model.njoints;
    const VectorX bt = RandomBTheta(n, rng);
    TaskDrift p4(c.model, Tcp(c.model), bt, CartesianLaw::kFixedBaseP4_36);
    for (int t = 0; t < 4; ++t) {
      const VectorX q = RandomConfiguration(c.model, rng);
      VectorX v = RandomVector(c.model.nv, rng, 1.0);
      Model fixed = c.model;
      fixed.base_type = BaseType::kFixed;
      fixed.X_W_base.setIdentity();
      fixed.X_W_base.linear() = Eigen::Map<const Quaternion>(q.data() + 3).normalized().toRotationMatrix();
      fixed.X_W_base.translation() = q.head<3>();
      testing::FinalizeModel(fixed);
      TaskDrift welded(fixed, Tcp(fixed), bt, CartesianLaw::kFloatingBase27);
      const Vector6 ref = welded.Compute(q.tail(n), v.tail(n));
      const Vector6 x = p4.Compute(q, v);
      EXPECT_LT((x - ref).norm(), 1e-12 * Scale(ref)) << "trial " << t;
      v.head<6>().setZero();
      EXPECT_LT((p4.Compute(q, v) - x).norm(), 1e-12 * Scale(ref)) << "base twist ignored, trial " << t;
    }
  }
}

#ifdef ORBITANK_HAVE_MUJOCO
/// x_dd0 from MuJoCo: B_theta as joint armature, mj_forward with zero applied force, then the
/// site's classical acceleration from mj_rnePostConstraint + mj_objectAcceleration (gravity off).
Vector6 MujocoDrift(testing::MujocoBridge& mj, const Model& m, int frame, const VectorX& bt,
                    const VectorX& q, const VectorX& v) {
  const int off = m.joint_v_offset();
  for (int j = 0; j < m.njoints; ++j) {
    mj.m()->dof_armature[mj.dof_map()[static_cast<std::size_t>(off + j)]] = bt[j];
  }
  mj.SetState(q, v);
  mj.ForwardDynamics(VectorX::Zero(m.nv));
  mj_rnePostConstraint(mj.m(), mj.d());
  mjtNum res[6];
  mj_objectAcceleration(mj.m(), mj.d(), mjOBJ_SITE, mj.site(frame), res, 0);
  Vector6 out;
  out << res[3], res[4], res[5], res[0], res[1], res[2];  // MuJoCo: [angular; linear]
  return out;
}

TEST(TaskDrift, MatchesMujocoWithMotorInertiaAsArmature) {
  std::mt19937 rng(5);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const Model m = GravityFree(c.model);
    const int f = Tcp(m);
    const int n = m.njoints;
    const VectorX bt = RandomBTheta(n, rng);
    testing::MujocoBridge mj(m);
    Data data(m);
    TaskDrift d27(c.model, f, bt, CartesianLaw::kFloatingBase27);
    for (int t = 0; t < 4; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v = t % 2 == 0 ? RandomVector(m.nv, rng, 1.0)
                                   : ZeroMomentumVelocity(m, data, q, RandomVector(n, rng, 1.0));
      const Vector6 ref = MujocoDrift(mj, m, f, bt, q, v);
      const Vector6 x = d27.Compute(q, v);
      EXPECT_LT((x - ref).norm(), 1e-9 * Scale(ref)) << "law 27, trial " << t << "\n"
                                                     << x.transpose() << "\n" << ref.transpose();
    }
    if (!m.floating()) continue;
    // P.4: MuJoCo's arm welded at the base pose, against TaskDrift on the floating model.
    TaskDrift p4(c.model, f, bt, CartesianLaw::kFixedBaseP4_36);
    for (int t = 0; t < 3; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v = RandomVector(m.nv, rng, 1.0);
      Model fixed = m;
      fixed.base_type = BaseType::kFixed;
      fixed.X_W_base.setIdentity();
      fixed.X_W_base.linear() = Eigen::Map<const Quaternion>(q.data() + 3).normalized().toRotationMatrix();
      fixed.X_W_base.translation() = q.head<3>();
      testing::FinalizeModel(fixed);
      testing::MujocoBridge mj_fixed(fixed);
      const Vector6 ref = MujocoDrift(mj_fixed, fixed, Tcp(fixed), bt, q.tail(n), v.tail(n));
      const Vector6 x = p4.Compute(q, v);
      EXPECT_LT((x - ref).norm(), 1e-9 * Scale(ref)) << "P.4, trial " << t;
    }
  }
}
#endif

// --- (b) finite differences along a simulated tau = 0 trajectory ------------------------------

/// One RK4 step of the rigid model at tau = 0 (B_theta on the joint diagonal; `locked`: base held,
/// only the joints move). aba: ForwardDynamics (needs B_theta = 0, not locked), else CRBA + RNEA.
void Rk4Step(const Model& m, Data& data, const VectorX& bt, bool locked, bool aba, double h, VectorX& q,
             VectorX& v) {
  const VectorX zero = VectorX::Zero(m.njoints);
  const auto acc = [&](const VectorX& qq, const VectorX& vv) -> VectorX {
    if (aba) return ForwardDynamics(m, data, qq, vv, VectorX::Zero(m.nv));
    return ReferenceAcceleration(m, data, qq, vv, bt, zero, locked);
  };
  VectorX qs(m.nq);
  const VectorX k1v = v, k1a = acc(q, v);
  Integrate(m, q, 0.5 * h * k1v, qs);
  const VectorX k2v = v + 0.5 * h * k1a, k2a = acc(qs, k2v);
  Integrate(m, q, 0.5 * h * k2v, qs);
  const VectorX k3v = v + 0.5 * h * k2a, k3a = acc(qs, k3v);
  Integrate(m, q, h * k3v, qs);
  const VectorX k4v = v + h * k3a, k4a = acc(qs, k4v);
  Integrate(m, q, (h / 6.0) * (k1v + 2.0 * k2v + 2.0 * k3v + k4v), qs);
  q = qs;
  v += (h / 6.0) * (k1a + 2.0 * k2a + 2.0 * k3a + k4a);
}

/// d/dt (J v) at t = 0 by a central difference of the TCP twist over +-h (4 RK4 steps each way).
Vector6 TwistRateFd(const Model& m, int frame, const VectorX& bt, bool locked, bool aba, const VectorX& q0,
                    const VectorX& v0, double h) {
  Data data(m);
  Vector6 tw[2];
  for (int s = 0; s < 2; ++s) {
    VectorX q = q0, v = v0;
    const double dt = (s == 0 ? h : -h) / 4.0;
    for (int k = 0; k < 4; ++k) Rk4Step(m, data, bt, locked, aba, dt, q, v);
    tw[s] = TcpTwist(m, data, frame, q, v);
  }
  return (tw[0] - tw[1]) / (2.0 * h);
}

TEST(TaskDrift, MatchesFiniteDifferencesOfTheSimulatedTwist) {
  // Central difference with h = 1e-4 s: truncation ~ h^2/6 |x'''| (< 1e-8 relative for rates of
  // ~1 rad/s), round-off ~ 1e-16 |V| / h ~ 1e-12; tolerance 1e-6 relative.
  constexpr double kH = 1e-4;
  std::mt19937 rng(6);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const Model m = GravityFree(c.model);
    const int f = Tcp(m);
    const int n = m.njoints;
    Data data(m);
    const VectorX bt = RandomBTheta(n, rng);
    for (int t = 0; t < 3; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v = t == 1 ? ZeroMomentumVelocity(m, data, q, RandomVector(n, rng, 1.0))
                               : RandomVector(m.nv, rng, 1.0);
      {  // ABA trajectory, B_theta = 0
        TaskDrift d(c.model, f, VectorX::Zero(n), CartesianLaw::kFloatingBase27);
        const Vector6 ref = TwistRateFd(m, f, bt, false, true, q, v, kH);
        const Vector6 x = d.Compute(q, v);
        EXPECT_LT((x - ref).norm(), 1e-6 * Scale(ref)) << "ABA, trial " << t;
      }
      {  // with the motor inertia
        TaskDrift d(c.model, f, bt, CartesianLaw::kFloatingBase27);
        const Vector6 ref = TwistRateFd(m, f, bt, false, false, q, v, kH);
        const Vector6 x = d.Compute(q, v);
        EXPECT_LT((x - ref).norm(), 1e-6 * Scale(ref)) << "law 27 with B_theta, trial " << t;
      }
      if (m.floating()) {  // P.4: base held, v_base = 0
        TaskDrift d(c.model, f, bt, CartesianLaw::kFixedBaseP4_36);
        VectorX v_locked = v;
        v_locked.head<6>().setZero();
        const Vector6 ref = TwistRateFd(m, f, bt, true, false, q, v_locked, kH);
        const Vector6 x = d.Compute(q, v);
        EXPECT_LT((x - ref).norm(), 1e-6 * Scale(ref)) << "P.4, trial " << t;
      }
    }
  }
}

// --- (c) operational-space identity F = Lambda (x_dd - x_dd0) ---------------------------------

TEST(TaskDrift, OperationalSpaceIdentityFloatingBase27) {
  // tau = J_gen^T F + N tau_n (13a), N of (23): the full model's TCP acceleration satisfies
  // Lambda_sigma (x_dd - x_dd0) = F (26) for zero and non-zero momentum; Phi = -Lambda_sigma x_dd0
  // is then the term of (27). Tolerance 1e-8 relative to |F| (Lambda up to ~1e3 kg).
  std::mt19937 rng(7);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const Model m = GravityFree(c.model);
    const int f = Tcp(m);
    const int n = m.njoints;
    if (PathDofs(m, f) < 6) continue;  // Lambda (24) needs a full-rank 6 x n Jacobian
    Data data(m);
    const VectorX bt = RandomBTheta(n, rng);
    TaskDrift drift(c.model, f, bt, CartesianLaw::kFloatingBase27);
    for (int t = 0; t < 6; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v = t % 2 == 0 ? ZeroMomentumVelocity(m, data, q, RandomVector(n, rng, 1.0))
                                   : RandomVector(m.nv, rng, 1.0);
      ForwardKinematics(m, data, q);
      Crba(m, data, q);
      ComputeReducedDynamics(m, data, f, bt);
      const MatrixX Msig_inv = data.M_sigma.inverse();
      const Matrix6 Lambda = data.Lambda_sigma;
      const Matrix6X Jg = data.J_gen;
      const MatrixX N = MatrixX::Identity(n, n) - Jg.transpose() * Lambda * Jg * Msig_inv;  // (23)
      const Vector6 F = RandomVector(6, rng, 20.0);
      const VectorX tau = Jg.transpose() * F + N * RandomVector(n, rng, 5.0);
      const VectorX vdot = ReferenceAcceleration(m, data, q, v, bt, tau, false);
      const Vector6 xdd = TcpAcceleration(m, data, f, q, v, vdot);
      const Vector6 x0 = drift.Compute(q, v);
      EXPECT_LT((Lambda * (xdd - x0) - F).norm(), 1e-8 * F.norm()) << "trial " << t;
      EXPECT_LT((Lambda * xdd + drift.Phi(Lambda) - F).norm(), 1e-8 * F.norm()) << "Phi, trial " << t;
    }
  }
}

TEST(TaskDrift, OperationalSpaceIdentityFixedBaseP4) {
  // Arm on a held base (29): tau = J^T F, (M + B_theta) q_dd + C q_dot = tau, x_dd = J q_dd +
  // J_dot q_dot: Lambda (x_dd - x_dd0) = F (30), Phi_s2 = Lambda (J M^-1 C q_dot - J_dot q_dot) (20).
  std::mt19937 rng(8);
  for (const Case& c : Cases()) {
    SCOPED_TRACE(c.name);
    const Model m = GravityFree(c.model);
    const int f = Tcp(m);
    const int n = m.njoints;
    if (PathDofs(m, f) < 6) continue;  // Lambda (30) needs a full-rank 6 x n Jacobian
    Data data(m);
    const VectorX bt = RandomBTheta(n, rng);
    TaskDrift drift(c.model, f, bt, CartesianLaw::kFixedBaseP4_36);
    for (int t = 0; t < 6; ++t) {
      const VectorX q = RandomConfiguration(m, rng);
      const VectorX v_meas = RandomVector(m.nv, rng, 1.0);  // measured base twist is ignored (29)
      VectorX v = v_meas;
      if (m.floating()) v.head<6>().setZero();
      ForwardKinematics(m, data, q);
      Matrix6X Jfull(6, m.nv);
      FrameJacobian(m, data, f, ReferenceFrame::kWorld, Jfull);
      const Matrix6X J = Jfull.rightCols(n);
      MatrixX Ma = Crba(m, data, q).bottomRightCorner(n, n);
      Ma.diagonal() += bt;
      const Matrix6 Lambda = (J * Ma.inverse() * J.transpose()).inverse();
      const Vector6 F = RandomVector(6, rng, 20.0);
      const VectorX tau = J.transpose() * F;
      const VectorX vdot = ReferenceAcceleration(m, data, q, v, bt, tau, true);
      const Vector6 xdd = TcpAcceleration(m, data, f, q, v, vdot);
      const Vector6 x0 = drift.Compute(q, v_meas);
      EXPECT_LT((Lambda * (xdd - x0) - F).norm(), 1e-8 * F.norm()) << "trial " << t;
      // (20) literally: Phi_s2 = Lambda (J M^-1 C q_dot - J_dot q_dot)
      const VectorX Cqd = NonLinearEffects(m, data, q, v).tail(n);
      ForwardKinematics(m, data, q, v);
      const Vector6 jdqd = FrameJdotV(m, data, f, ReferenceFrame::kWorld);
      const Vector6 phi20 = Lambda * (J * Ma.inverse() * Cqd - jdqd);
      EXPECT_LT((drift.Phi(Lambda) - phi20).norm(), 1e-9 * Scale(phi20)) << "(20), trial " << t;
    }
  }
}

// --- (e) allocation-free, robustness, configuration errors ------------------------------------

TEST(TaskDrift, ComputeDoesNotAllocate) {
  for (BaseType base : {BaseType::kFloating, BaseType::kFixed}) {
    const Model model = LoadBuiltinRobot(base).model;
    Data data(model);
    std::mt19937 rng(9);
    const VectorX bt = RandomBTheta(model.njoints, rng);
    const VectorX q = RandomConfiguration(model, rng);
    const VectorX v = RandomVector(model.nv, rng, 1.0);
    Crba(model, data, q);
    for (CartesianLaw law : {CartesianLaw::kFloatingBase27, CartesianLaw::kFixedBaseP4_36}) {
      TaskDrift drift(model, model.tcp_frame, bt, law);
      ControllerTerms ct(model, model.tcp_frame, bt, law, q);
      Vector6 sink = Vector6::Zero();
      testing::AllocationCounter counter;
      for (int k = 0; k < 3; ++k) {
        sink += drift.Compute(q, v);
        sink += drift.Compute(q, v, data.M);
        sink += drift.Compute(ct.data, v, ct.J_full, ct.JMinv);
        sink += drift.Phi(Matrix6::Identity());
      }
      EXPECT_EQ(counter.count(), 0u);
      EXPECT_TRUE(sink.allFinite());
    }
  }
}

TEST(TaskDrift, NonFiniteInputGivesZeroAndNotOk) {
  const Model model = LoadBuiltinRobot(BaseType::kFloating).model;
  TaskDrift drift(model, model.tcp_frame, VectorX::Constant(model.njoints, 0.5), CartesianLaw::kFloatingBase27);
  VectorX q = model.Neutral();
  VectorX v = VectorX::Constant(model.nv, 0.1);
  v[8] = std::nan("");
  const Vector6 x = drift.Compute(q, v);
  EXPECT_FALSE(drift.ok());
  EXPECT_EQ(x, Vector6::Zero());
  v[8] = 0.1;
  EXPECT_TRUE(drift.Compute(q, v).allFinite());
  EXPECT_TRUE(drift.ok());
}

TEST(TaskDrift, RejectsBadConfiguration) {
  const Model model = LoadBuiltinRobot(BaseType::kFloating).model;
  const VectorX ok = VectorX::Constant(model.njoints, 0.5);
  EXPECT_THROW(TaskDrift(model, -1, ok, CartesianLaw::kFloatingBase27), ConfigError);
  EXPECT_THROW(TaskDrift(model, static_cast<int>(model.frames.size()), ok, CartesianLaw::kFloatingBase27),
               ConfigError);
  EXPECT_THROW(TaskDrift(model, model.tcp_frame, VectorX::Constant(3, 0.5), CartesianLaw::kFloatingBase27),
               ConfigError);
  VectorX neg = ok;
  neg[2] = -0.1;
  EXPECT_THROW(TaskDrift(model, model.tcp_frame, neg, CartesianLaw::kFixedBaseP4_36), ConfigError);
  neg[2] = std::nan("");
  EXPECT_THROW(TaskDrift(model, model.tcp_frame, neg, CartesianLaw::kFixedBaseP4_36), ConfigError);
}

}  // namespace
}  // namespace orbitank
