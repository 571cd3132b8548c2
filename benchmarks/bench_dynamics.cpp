// Rigid-body dynamics timings on the built-in floating-base robot (nv = 13), orbitank against
// MuJoCo 2.2.2 on the same model (exported by tests/testing/mujoco_bridge) in the same binary.
// Each iteration cycles through 64 fixed random states. MuJoCo counterparts include the pipeline
// stages the quantity needs, as ours do (ours recompute the kinematics in every call):
//   FK + TCP Jacobian: mj_kinematics + mj_comPos + mj_jacSite
//   mass matrix:       mj_kinematics + mj_comPos + mj_crb + mj_fullM
//   bias C v + g:      mj_kinematics + mj_comPos + mj_comVel + mj_rne(flg_acc = 0)
//   forward dynamics:  mj_forward
// Results: docs/benchmarks.md.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "testing/random_model.hpp"
#ifdef ORBITANK_HAVE_MUJOCO
#include "testing/mujoco_bridge.hpp"
#endif

namespace orbitank {
namespace {

constexpr int kStates = 64;

struct Setup {
  Robot robot = LoadBuiltinRobot(BaseType::kFloating);
  const Model& model = robot.model;
  Data data{model};
  std::vector<VectorX> q, v, tau;
  VectorX extra;
  Matrix6X J;
  Setup() : J(6, robot.model.nv) {
    std::mt19937 rng(42);
    for (int s = 0; s < kStates; ++s) {
      q.push_back(testing::RandomConfiguration(model, rng));
      v.push_back(testing::RandomVector(model.nv, rng, 0.5));
      VectorX t = testing::RandomVector(model.nv, rng, 20.0);
      t.head<6>().setZero();
      tau.push_back(t);
    }
    extra = VectorX::Constant(model.njoints, 0.5);
  }
};

Setup& Get() {
  static Setup setup;
  return setup;
}

void BM_Orbitank_FkTcpJacobian(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    ForwardKinematics(s.model, s.data, s.q[static_cast<std::size_t>(k)]);
    FrameJacobian(s.model, s.data, s.model.tcp_frame, ReferenceFrame::kWorld, s.J);
    benchmark::DoNotOptimize(s.J.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_FkTcpJacobian);

void BM_Orbitank_MassMatrix(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    benchmark::DoNotOptimize(Crba(s.model, s.data, s.q[static_cast<std::size_t>(k)]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_MassMatrix);

void BM_Orbitank_Bias(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    const auto i = static_cast<std::size_t>(k);
    benchmark::DoNotOptimize(NonLinearEffects(s.model, s.data, s.q[i], s.v[i]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_Bias);

void BM_Orbitank_ForwardDynamics(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    const auto i = static_cast<std::size_t>(k);
    benchmark::DoNotOptimize(ForwardDynamics(s.model, s.data, s.q[i], s.v[i], s.tau[i]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_ForwardDynamics);

/// The alternative: CRBA + RNEA + tree-sparse L^T D L (ForwardDynamics runs ABA).
void BM_Orbitank_ForwardDynamicsCrba(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    const auto i = static_cast<std::size_t>(k);
    benchmark::DoNotOptimize(ForwardDynamicsCrba(s.model, s.data, s.q[i], s.v[i], s.tau[i]).data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_ForwardDynamicsCrba);

/// Everything the (27) controller needs from the rigid body: M_s, TCP pose/Jacobian, then
/// M_sigma, J_gen, Lambda_sigma.
void BM_Orbitank_LambdaSigmaPipeline(benchmark::State& st) {
  Setup& s = Get();
  int k = 0;
  for (auto _ : st) {
    const auto i = static_cast<std::size_t>(k);
    Crba(s.model, s.data, s.q[i]);
    ForwardKinematics(s.model, s.data, s.q[i]);
    ComputeReducedDynamics(s.model, s.data, s.model.tcp_frame, s.extra);
    benchmark::DoNotOptimize(s.data.Lambda_sigma.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Orbitank_LambdaSigmaPipeline);

/// The reduction (21)-(24) alone, from M_s and the pose already computed.
void BM_Orbitank_ReducedDynamicsOnly(benchmark::State& st) {
  Setup& s = Get();
  Crba(s.model, s.data, s.q[0]);
  ForwardKinematics(s.model, s.data, s.q[0]);
  for (auto _ : st) {
    ComputeReducedDynamics(s.model, s.data, s.model.tcp_frame, s.extra);
    benchmark::DoNotOptimize(s.data.Lambda_sigma.data());
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_Orbitank_ReducedDynamicsOnly);

#ifdef ORBITANK_HAVE_MUJOCO
struct MjSetup {
  testing::MujocoBridge bridge{Get().model};
  std::vector<std::vector<double>> qpos, qvel, qfrc;
  MjSetup() {
    Setup& s = Get();
    mjModel* m = bridge.m();
    for (int k = 0; k < kStates; ++k) {
      const auto i = static_cast<std::size_t>(k);
      bridge.SetState(s.q[i], s.v[i]);
      qpos.emplace_back(bridge.d()->qpos, bridge.d()->qpos + m->nq);
      qvel.emplace_back(bridge.d()->qvel, bridge.d()->qvel + m->nv);
      qfrc.emplace_back(s.tau[i].data(), s.tau[i].data() + m->nv);
    }
  }
  void Load(int k) {
    const auto i = static_cast<std::size_t>(k);
    mjData* d = bridge.d();
    mju_copy(d->qpos, qpos[i].data(), bridge.m()->nq);
    mju_copy(d->qvel, qvel[i].data(), bridge.m()->nv);
    mju_copy(d->qfrc_applied, qfrc[i].data(), bridge.m()->nv);
  }
};

MjSetup& GetMj() {
  static MjSetup setup;
  return setup;
}

// The state copy (qpos, qvel, qfrc_applied: 33 doubles) is inside the timed loop for MuJoCo,
// while ours reads its inputs directly; it costs a few ns.
void BM_Mujoco_FkTcpJacobian(benchmark::State& st) {
  MjSetup& s = GetMj();
  const mjModel* m = s.bridge.m();
  mjData* d = s.bridge.d();
  const int site = s.bridge.site(Get().model.tcp_frame);
  std::vector<double> jacp(static_cast<std::size_t>(3 * m->nv));
  std::vector<double> jacr(static_cast<std::size_t>(3 * m->nv));
  int k = 0;
  for (auto _ : st) {
    s.Load(k);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_jacSite(m, d, jacp.data(), jacr.data(), site);
    benchmark::DoNotOptimize(jacp.data());
    benchmark::DoNotOptimize(jacr.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Mujoco_FkTcpJacobian);

void BM_Mujoco_MassMatrix(benchmark::State& st) {
  MjSetup& s = GetMj();
  const mjModel* m = s.bridge.m();
  mjData* d = s.bridge.d();
  std::vector<double> full(static_cast<std::size_t>(m->nv * m->nv));
  int k = 0;
  for (auto _ : st) {
    s.Load(k);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, full.data(), d->qM);
    benchmark::DoNotOptimize(full.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Mujoco_MassMatrix);

void BM_Mujoco_Bias(benchmark::State& st) {
  MjSetup& s = GetMj();
  const mjModel* m = s.bridge.m();
  mjData* d = s.bridge.d();
  std::vector<double> bias(static_cast<std::size_t>(m->nv));
  int k = 0;
  for (auto _ : st) {
    s.Load(k);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_comVel(m, d);
    mj_rne(m, d, 0, bias.data());
    benchmark::DoNotOptimize(bias.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Mujoco_Bias);

void BM_Mujoco_ForwardDynamics(benchmark::State& st) {
  MjSetup& s = GetMj();
  const mjModel* m = s.bridge.m();
  mjData* d = s.bridge.d();
  int k = 0;
  for (auto _ : st) {
    s.Load(k);
    mj_forward(m, d);
    benchmark::DoNotOptimize(d->qacc);
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Mujoco_ForwardDynamics);

/// Lambda_sigma from MuJoCo's M and site Jacobian with the same Eigen reduction as ours
/// (in MuJoCo's velocity coordinates; the cost is the same).
void BM_Mujoco_LambdaSigmaPipeline(benchmark::State& st) {
  MjSetup& s = GetMj();
  const mjModel* m = s.bridge.m();
  mjData* d = s.bridge.d();
  const int nv = m->nv;
  const int n = nv - 6;
  const int site = s.bridge.site(Get().model.tcp_frame);
  Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor> M(nv, nv);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jp(3, nv);
  Eigen::Matrix<double, 3, Eigen::Dynamic, Eigen::RowMajor> jr(3, nv);
  Matrix6X J(6, nv);
  Matrix6X Mbinv_Mc(6, n);
  MatrixX M_sigma(n, n);
  Matrix6X J_gen(6, n);
  MatrixX Y(n, 6);
  Eigen::LLT<Matrix6> llt_b(6);
  Eigen::LLT<MatrixX> llt_s(n);
  Eigen::LDLT<Matrix6> ldlt(6);
  Matrix6 Lambda;
  const VectorX extra = VectorX::Constant(n, 0.5);
  int k = 0;
  for (auto _ : st) {
    s.Load(k);
    mj_kinematics(m, d);
    mj_comPos(m, d);
    mj_crb(m, d);
    mj_fullM(m, M.data(), d->qM);
    mj_jacSite(m, d, jp.data(), jr.data(), site);
    J.topRows<3>() = jp;
    J.bottomRows<3>() = jr;
    llt_b.compute(M.topLeftCorner<6, 6>());
    Mbinv_Mc = M.topRightCorner(6, n);
    llt_b.solveInPlace(Mbinv_Mc);
    M_sigma = M.bottomRightCorner(n, n);
    M_sigma.noalias() -= M.topRightCorner(6, n).transpose() * Mbinv_Mc;
    M_sigma.diagonal() += extra;
    J_gen = J.rightCols(n);
    J_gen.noalias() -= J.leftCols<6>() * Mbinv_Mc;
    llt_s.compute(M_sigma);
    Y = J_gen.transpose();
    llt_s.matrixL().solveInPlace(Y);
    Matrix6 A;
    A.noalias() = Y.transpose() * Y;
    ldlt.compute(A);
    Lambda = ldlt.solve(Matrix6::Identity());
    benchmark::DoNotOptimize(Lambda.data());
    benchmark::ClobberMemory();
    k = (k + 1) % kStates;
  }
}
BENCHMARK(BM_Mujoco_LambdaSigmaPipeline);
#endif

}  // namespace
}  // namespace orbitank

BENCHMARK_MAIN();
