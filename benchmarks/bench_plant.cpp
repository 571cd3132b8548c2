// Plant step cost on the built-in CAESAR-like robot: one Step = one 4 kHz control period.
// Default: the multirate step, 7 RK4 substeps of the stiff part on M_s^-1 and the bias at 3 nodes
// per period (plant.integrator: multirate, docs/plant.md "Integrator"). Rk4_2: RK4 of the whole
// system with 2 substeps (8 kHz, the former default): a full forward dynamics at every stage;
// Rk4_8: RK4 at about the multirate step's accuracy.
// Reports time per Step, simulated seconds per wall-clock second ("x_realtime") and the
// energy-ledger residual after the timed steps ("residual_J", the integration error).
#include <benchmark/benchmark.h>

#include <cmath>

#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot_loader.hpp"

namespace {

using namespace orbitank;

void RunPlant(benchmark::State& st, PlantOptions options) {
  const Robot robot = LoadBuiltinRobot();
  Plant plant(robot, options);
  PlantState s = plant.RestState(robot.q_home);
  for (int j = 0; j < 7; ++j) {
    s.v[6 + j] = 0.05 * (j + 1);
    s.dtheta[j] = s.v[6 + j];
  }
  plant.Reset(s);
  Command cmd;
  cmd.Resize(7);
  Measurement m;
  m.Resize(7);
  int k = 0;
  for (int w = 0; w < 500; ++w) plant.Step(cmd);  // warm-up
  for (auto _ : st) {
    cmd.u.setConstant(5.0 * std::sin(0.001 * k++));
    plant.Sense(&m);
    benchmark::DoNotOptimize(plant.Step(cmd));
    if (plant.status() != PlantStatus::kOk) st.SkipWithError("plant failed");
  }
  st.counters["x_realtime"] = benchmark::Counter(
      static_cast<double>(st.iterations()) * plant.control_dt(), benchmark::Counter::kIsRate);
  st.counters["substeps"] = options.substeps;
  st.counters["residual_J"] = plant.energy().Residual();
}

void BM_PlantStep_Default(benchmark::State& st) { RunPlant(st, PlantOptions{}); }
BENCHMARK(BM_PlantStep_Default)->Unit(benchmark::kMicrosecond);

void BM_PlantStep_FrictionOff(benchmark::State& st) {
  PlantOptions o;
  o.friction = false;
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_FrictionOff)->Unit(benchmark::kMicrosecond);

PlantOptions Rk4(int substeps) {
  PlantOptions o;
  o.integrator = PlantIntegrator::kRk4;
  o.substeps = substeps;
  return o;
}

void BM_PlantStep_Rk4_2Substeps(benchmark::State& st) { RunPlant(st, Rk4(2)); }
BENCHMARK(BM_PlantStep_Rk4_2Substeps)->Unit(benchmark::kMicrosecond);

void BM_PlantStep_Rk4_8Substeps(benchmark::State& st) { RunPlant(st, Rk4(8)); }
BENCHMARK(BM_PlantStep_Rk4_8Substeps)->Unit(benchmark::kMicrosecond);

void BM_PlantStep_WithContactAndTarget(benchmark::State& st) {
  PlantOptions o;
  WallContact wall;
  wall.frame = "tcp";
  wall.point_W = Vector3(5.0, 0.0, 0.0);
  wall.normal_W = -Vector3::UnitX();
  o.walls.push_back(wall);
  o.target.enabled = true;
  o.target.frame = "tcp";
  o.target.position_W = Vector3(4.0, 0.0, 0.0);
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_WithContactAndTarget)->Unit(benchmark::kMicrosecond);

// As scenarios/tank_worth.yaml: 8 ramped wrench scripts on 2 sites (TCP, bus) and the base
// attitude control (the full M_s^-1 at the nodes, no node carried over between periods).
void BM_PlantStep_WithWrenchesAndAttitudeControl(benchmark::State& st) {
  PlantOptions o;
  o.base_attitude_control.enabled = true;
  o.base_attitude_control.max_torque = Vector3::Constant(30.0);
  for (int i = 0; i < 8; ++i) {
    ExternalWrenchScript w;
    w.kind = WrenchProfile::kRamp;
    w.frame = i < 4 ? "" : "satellite_bus";
    w.start = 0.0;
    w.duration = 0.5;
    w.wrench << 16.7, 17.2, 7.2, 0.0, 0.0, 0.0;
    if (i % 2 == 1) w.wrench = -w.wrench;
    o.wrenches.push_back(w);
  }
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_WithWrenchesAndAttitudeControl)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
