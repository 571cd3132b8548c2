// Cost of the operational-space Coriolis term (control/task_drift.hpp) on the built-in floating
// robot (nv = 13): TCP drift acceleration x_dd0 and Phi = -Lambda x_dd0 for the laws (27) and (36).
//  - BM_TaskDriftReuseM: Compute(q, v, M_s) with the caller's CRBA mass matrix (what the
//    controller would call right after its own Crba in UpdateModel).
//  - BM_TaskDriftSelfContained: Compute(q, v), which runs its own CRBA.
//  - BM_TaskDriftReuseFactors: Compute(data, v, J_full, J M^-1), reusing the controller's
//    reduced dynamics / J M^-1 (no mass matrix, no factorization here): the path to wire in.
// Arg law27 = 1: kFloatingBase27 (13 x 13 solve), 0: kFixedBaseP4_36 (7 x 7 solve).
#include <benchmark/benchmark.h>

#include <random>

#include "orbitank/control/task_drift.hpp"
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

struct DriftSetup {
  explicit DriftSetup(CartesianLaw law)
      : robot(LoadBuiltinRobot()),
        data(robot.model),
        drift(robot.model, robot.model.tcp_frame, VectorX::Constant(robot.model.njoints, 0.6), law) {
    std::mt19937 rng(1);
    std::uniform_real_distribution<double> u(-0.5, 0.5);
    q = robot.HomeConfiguration();
    for (int j = 0; j < robot.model.njoints; ++j) q[robot.model.joint_q_offset() + j] += u(rng);
    v = VectorX::Zero(robot.model.nv);
    for (int i = 0; i < robot.model.nv; ++i) v[i] = 0.2 * u(rng);
    const Model& m = robot.model;
    const int n = m.njoints;
    const VectorX bt = VectorX::Constant(n, 0.6);
    ForwardKinematics(m, data, q);
    Crba(m, data, q);
    J_full.setZero(6, m.nv);
    FrameJacobian(m, data, m.tcp_frame, ReferenceFrame::kWorld, J_full);
    if (law == CartesianLaw::kFloatingBase27) {
      ComputeReducedDynamics(m, data, m.tcp_frame, bt);
      JMinv = data.J_gen * data.M_sigma.inverse();
    } else {
      MatrixX Ma = data.M.bottomRightCorner(n, n);
      Ma.diagonal() += bt;
      JMinv = J_full.rightCols(n) * Ma.inverse();
    }
  }
  Robot robot;
  Data data;
  TaskDrift drift;
  VectorX q, v;
  Matrix6X J_full, JMinv;
};

CartesianLaw LawOf(const benchmark::State& st) {
  return st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36;
}

void BM_TaskDriftReuseM(benchmark::State& st) {
  DriftSetup s(LawOf(st));
  const Matrix6 Lambda = Matrix6::Identity() * 20.0;
  for (auto _ : st) {
    const Vector6& x = s.drift.Compute(s.q, s.v, s.data.M);
    Vector6 phi = s.drift.Phi(Lambda);
    benchmark::DoNotOptimize(x.data());
    benchmark::DoNotOptimize(phi.data());
  }
}
BENCHMARK(BM_TaskDriftReuseM)->Arg(0)->Arg(1)->ArgName("law27");

void BM_TaskDriftSelfContained(benchmark::State& st) {
  DriftSetup s(LawOf(st));
  for (auto _ : st) {
    const Vector6& x = s.drift.Compute(s.q, s.v);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_TaskDriftSelfContained)->Arg(0)->Arg(1)->ArgName("law27");

void BM_TaskDriftReuseFactors(benchmark::State& st) {
  DriftSetup s(LawOf(st));
  for (auto _ : st) {
    const Vector6& x = s.drift.Compute(s.data, s.v, s.J_full, s.JMinv);
    benchmark::DoNotOptimize(x.data());
  }
}
BENCHMARK(BM_TaskDriftReuseFactors)->Arg(0)->Arg(1)->ArgName("law27");

}  // namespace
}  // namespace orbitank

BENCHMARK_MAIN();
