// Control step timings on the built-in robot (docs/benchmarks.md, "Control").
//  - BM_ControlStepModelTick: one full ControlCascade::Update on a model-update tick
//    (sensors -> u: FK, J, M, reduced dynamics, Lambda, P/Q, K_c, D_c, N, tank, torque loop).
//  - BM_ControlStepHeldTick: a tick between model updates (model terms held).
//  - BM_ControlStepModelTickFaults: the model tick with faults active (issue 12): joint 3
//    declared locked (the reconfigured 6-joint law, null space and task inertia) and the
//    recorded torque readings with spikes (5 % of the samples of joint 2, bridged).
//  - BM_KinematicsAndModelUpdate: CartesianImpedanceController::UpdateKinematics (FK, TCP
//    Jacobian and twist, needed every tick) + UpdateModel (the model-rate terms);
//    BM_KinematicsOnly: the first alone, so the model update alone is the difference.
// Each iteration feeds the next of 2000 recorded consecutive measurements (0.5 s of a 2 cm
// Cartesian step response, 4 kHz): the model terms really change from tick to tick, as they do
// in operation (the eigen-decomposition of Lambda is warm-started from the previous update, so
// replaying one frozen measurement would flatter it).
#include <vector>

#include <benchmark/benchmark.h>

#include "orbitank/control/control_cascade.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace orbitank {
namespace {

struct Fixture {
  explicit Fixture(int period, CartesianLaw law, bool faults = false)
      : robot(LoadBuiltinRobot()), plant(robot, PlantOptions()), ctrl(robot, Params(period, law)) {
    if (faults) {
      Fault spikes;
      spikes.kind = FaultKind::kSpikes;
      spikes.channel = FaultChannel::kTau;
      spikes.joint = 2;
      spikes.magnitude = 20.0;
      spikes.probability = 0.05;
      plant.SetFaults({spikes});
      failed_joint = 2;  // 0-based: joint 3
    }
    plant.Reset(plant.RestState(robot.q_home));
    cmd.Resize(robot.model.njoints);
    plant.Sense(&m);
    Activate(m);
    CartesianReference ref;
    ref.X_WD = ctrl.diagnostics().X_WT;
    ref.X_WD.translation().x() += 0.02;
    ctrl.SetCartesianReference(ref);
    for (int k = 0; k < 20; ++k) plant.RunTick(ctrl, &m, &cmd);  // warm-up
    recorded.reserve(kRecorded);
    for (int k = 0; k < kRecorded; ++k) {
      plant.RunTick(ctrl, &m, &cmd);
      recorded.push_back(m);
      q_rec.push_back(plant.state().q);
      v_rec.push_back(plant.state().v);
    }
  }
  // The next recorded measurement (cycling). At the wrap the recording jumps back 0.5 s, which
  // the fault supervisor rightly reads as implausible (it would latch the safe hold and the
  // benchmark would time the hold): re-activate there, once per 2000 ticks.
  const Measurement& Next() {
    if (next == 0) Activate(recorded[0]);
    const Measurement& r = recorded[next];
    next = (next + 1) % recorded.size();
    return r;
  }
  void Activate(const Measurement& meas) {
    ctrl.Activate(meas);
    if (failed_joint >= 0) ctrl.DeclareJointFailure(failed_joint, JointFailure::kLocked);
  }
  // Counts the ticks that ran the control law (not the safe hold nor a fallback).
  void Count(std::uint32_t status) {
    law_ticks += (status & (kControlSafeHold | kControlBadInput | kControlSensorFault)) ? 0 : 1;
  }
  double law_ticks = 0.0;
  static constexpr int kRecorded = 2000;
  static CascadeParams Params(int period, CartesianLaw law) {
    CascadeParams p;
    p.model_update_period = period;
    p.impedance.law = law;
    return p;
  }
  Robot robot;
  Plant plant;
  ControlCascade ctrl;
  Measurement m;
  Command cmd;
  std::vector<Measurement> recorded;
  std::vector<VectorX> q_rec, v_rec;
  std::size_t next = 0;
  int failed_joint = -1;
};

void BM_ControlStepModelTick(benchmark::State& st) {
  // period 1: every Update is a model-update tick.
  Fixture f(1, st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36);
  double sweeps = 0.0;
  for (auto _ : st) {
    f.Count(f.ctrl.Update(f.Next(), 2.5e-4, &f.cmd));
    benchmark::DoNotOptimize(f.cmd.u.data());
    sweeps += f.ctrl.impedance_controller().state().eigen_sweeps;
  }
  st.counters["jacobi_sweeps"] = benchmark::Counter(sweeps, benchmark::Counter::kAvgIterations);
  st.counters["law_ticks"] = benchmark::Counter(f.law_ticks, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ControlStepModelTick)->Arg(0)->Arg(1)->ArgName("law27");

void BM_ControlStepModelTickFaults(benchmark::State& st) {
  Fixture f(1, CartesianLaw::kFixedBaseP4_36, true);
  double failed = 0.0;
  for (auto _ : st) {
    f.Count(f.ctrl.Update(f.Next(), 2.5e-4, &f.cmd));
    benchmark::DoNotOptimize(f.cmd.u.data());
    failed += f.ctrl.diagnostics().failed_joints != 0 ? 1.0 : 0.0;
  }
  st.counters["law_ticks"] = benchmark::Counter(f.law_ticks, benchmark::Counter::kAvgIterations);
  st.counters["reconfigured"] = benchmark::Counter(failed, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ControlStepModelTickFaults);

void BM_ControlStepHeldTick(benchmark::State& st) {
  Fixture f(100, CartesianLaw::kFixedBaseP4_36);  // period 100: nearly every tick holds the model
  for (auto _ : st) {
    f.Count(f.ctrl.Update(f.Next(), 2.5e-4, &f.cmd));
    benchmark::DoNotOptimize(f.cmd.u.data());
  }
  st.counters["law_ticks"] = benchmark::Counter(f.law_ticks, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_ControlStepHeldTick);

// The recorded plant states (q, v): the impedance controller's own kinematics and model update.
void BM_KinematicsAndModelUpdate(benchmark::State& st) {
  Fixture f(1, st.range(0) ? CartesianLaw::kFloatingBase27 : CartesianLaw::kFixedBaseP4_36);
  auto& imp = const_cast<CartesianImpedanceController&>(f.ctrl.impedance_controller());
  std::size_t i = 0;
  for (auto _ : st) {
    imp.UpdateKinematics(f.q_rec[i], f.v_rec[i]);
    benchmark::DoNotOptimize(imp.UpdateModel());
    i = (i + 1) % f.q_rec.size();
  }
}
BENCHMARK(BM_KinematicsAndModelUpdate)->Arg(0)->Arg(1)->ArgName("law27");

void BM_KinematicsOnly(benchmark::State& st) {
  Fixture f(1, CartesianLaw::kFixedBaseP4_36);
  auto& imp = const_cast<CartesianImpedanceController&>(f.ctrl.impedance_controller());
  std::size_t i = 0;
  for (auto _ : st) {
    imp.UpdateKinematics(f.q_rec[i], f.v_rec[i]);
    benchmark::DoNotOptimize(imp.state().V_T.data());
    i = (i + 1) % f.q_rec.size();
  }
}
BENCHMARK(BM_KinematicsOnly);

}  // namespace
}  // namespace orbitank

BENCHMARK_MAIN();
