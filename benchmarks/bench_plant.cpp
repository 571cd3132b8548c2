// Plant step cost on the built-in CAESAR-like robot: one Step = one 4 kHz control period with
// its RK4 substeps (2 by default -> 8 RK4 stage evaluations, each a forward kinematics, the
// frame Jacobians of the wrench sites and a full floating-base forward dynamics).
// Reports time per Step and simulated seconds per wall-clock second ("x_realtime").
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
}

void BM_PlantStep_Default(benchmark::State& st) { RunPlant(st, PlantOptions{}); }
BENCHMARK(BM_PlantStep_Default)->Unit(benchmark::kMicrosecond);

void BM_PlantStep_FrictionOff(benchmark::State& st) {
  PlantOptions o;
  o.friction = false;
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_FrictionOff)->Unit(benchmark::kMicrosecond);

void BM_PlantStep_OneSubstep(benchmark::State& st) {
  PlantOptions o;
  o.substeps = 1;  // RK4 at 4 kHz
  RunPlant(st, o);
}
BENCHMARK(BM_PlantStep_OneSubstep)->Unit(benchmark::kMicrosecond);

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
