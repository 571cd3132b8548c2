// Plant step cost on the built-in CAESAR-like robot: one Step = one 4 kHz control period.
// Default: RK4 of the whole system, 2 substeps (8 kHz): a full forward dynamics at every stage.
// Multirate_7: 7 RK4 substeps of the stiff part on M_s^-1 and the bias at 3 nodes per period
// (plant.integrator: multirate); Rk4_8: RK4 at about the multirate step's accuracy.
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

void BM_PlantStep_Multirate_7Substeps(benchmark::State& st) {
  PlantOptions o;
  o.integrator = PlantIntegrator::kMultirate;
  o.substeps = 7;  // meets the 1e-5 rad accuracy target (tests/plant/plant_accuracy_test.cpp)
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_Multirate_7Substeps)->Unit(benchmark::kMicrosecond);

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

}  // namespace

BENCHMARK_MAIN();
