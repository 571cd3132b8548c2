// Control step timings on the built-in robot (docs/benchmarks.md, "Control").
//  - BM_ControlStepModelTick: one full ControlCascade::Update on a model-update tick
//    (sensors -> u: FK, J, M, reduced dynamics, Lambda, P/Q, K_c, D_c, N, tank, torque loop).
//  - BM_ControlStepHeldTick: a tick between model updates (model terms held).
//  - BM_ModelUpdateOnly: CartesianImpedanceController::UpdateModel alone.
#include <benchmark/benchmark.h>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

struct Fixture {
  explicit Fixture(int period, CartesianLaw law, bool eig = true)
      : robot(LoadBuiltinRobot()), plant(robot, PlantOptions()), ctrl(robot, Params(period, law, eig)) {
    plant.Reset(plant.RestState(robot.q_home));
    cmd.Resize(robot.model.njoints);
    plant.Sense(&m);
    ctrl.Activate(m);
    CartesianReference ref;
    ref.X_WD = ctrl.diagnostics().X_WT;
    ref.X_WD.translation().x() += 0.01;
    ctrl.SetCartesianReference(ref);
    for (int k = 0; k < 500; ++k) plant.RunTick(ctrl, &m, &cmd);  // warm-up rollout
    plant.Sense(&m);
  }
  static CascadeParams Params(int period, CartesianLaw law, bool eig) {
    CascadeParams p;
    p.diagnostic_eigenvalues = eig;
    p.impedance.check_kconst_bound = eig;
    p.model_update_period = period;
    p.impedance.law = law;
    return p;
  }
  Robot robot;
  Plant plant;
  ControlCascade ctrl;
  Measurement m;
  Command cmd;
};

void BM_ControlStepModelTick(benchmark::State& st) {
  // period 1: every Update is a model-update tick.
  Fixture f(1, st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36);
  for (auto _ : st) {
    f.ctrl.Update(f.m, 2.5e-4, &f.cmd);
    benchmark::DoNotOptimize(f.cmd.u.data());
  }
}
BENCHMARK(BM_ControlStepModelTick)->Arg(0)->Arg(1)->ArgName("law27");

void BM_ControlStepModelTickLean(benchmark::State& st) {
  // Without the diagnostic eigenvalue solves (CascadeParams::diagnostic_eigenvalues and
  // CartesianImpedanceParams::check_kconst_bound = false).
  Fixture f(1, st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36, false);
  for (auto _ : st) {
    f.ctrl.Update(f.m, 2.5e-4, &f.cmd);
    benchmark::DoNotOptimize(f.cmd.u.data());
  }
}
BENCHMARK(BM_ControlStepModelTickLean)->Arg(0)->Arg(1)->ArgName("law27");

void BM_ControlStepHeldTick(benchmark::State& st) {
  Fixture f(100, CartesianLaw::kFixedBaseP4_36);  // period 100: nearly every tick holds the model
  for (auto _ : st) {
    f.ctrl.Update(f.m, 2.5e-4, &f.cmd);
    benchmark::DoNotOptimize(f.cmd.u.data());
  }
}
BENCHMARK(BM_ControlStepHeldTick);

void BM_ModelUpdateOnly(benchmark::State& st) {
  Fixture f(1, st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36);
  CartesianImpedanceController& imp = const_cast<CartesianImpedanceController&>(f.ctrl.impedance_controller());
  for (auto _ : st) {
    benchmark::DoNotOptimize(imp.UpdateModel());
  }
}
BENCHMARK(BM_ModelUpdateOnly)->Arg(0)->Arg(1)->ArgName("law27");

}  // namespace
}  // namespace orbitank

BENCHMARK_MAIN();
