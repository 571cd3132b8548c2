// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs one scenario: builds the robot (nominal for the controller, perturbed for the plant), the
// plant and the scenario's controller, then loops  Sense -> controller Update -> Step  at the
// control rate, feeding the trajectory (Controller::SetCartesianReference) and accumulating the
// metrics (metrics.hpp) from the plant's ground truth and the controller's telemetry
// (interface/telemetry.hpp). Writes into out_dir:
//   timeseries.csv   the log (decimated to output.log_rate_hz)
//   timeseries_units.csv  the unit of each of its columns ("column,unit")
//   summary.json     metrics, threshold checks, status (run_summary.hpp)
//   scenario.yaml    the fully resolved scenario (rerun it to repeat the run exactly)
// The loop stops cleanly on divergence (plant failure, non-finite or runaway state) or when
// *interrupt becomes true; the CSV then holds every tick up to that point, and the status says so.
#include <atomic>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/event_outcome.hpp"
#include "orbitank/scenario/metrics.hpp"
#include "orbitank/scenario/passivity_margin.hpp"
#include "orbitank/scenario/scenario.hpp"
#include "orbitank/scenario/status_counts.hpp"
#include "orbitank/scenario/trajectory.hpp"

namespace orbitank {

enum class RunStatus { kCompleted, kInterrupted, kDiverged };
const char* ToString(RunStatus status);

struct RunProgress {
  double t = 0.0;         ///< simulated time [s]
  double duration = 0.0;  ///< scenario duration [s]
  double wall = 0.0;      ///< wall time so far [s]
};

struct RunOptions {
  std::string out_dir;  ///< where to write (created); empty = write nothing
  const std::atomic<bool>* interrupt = nullptr;      ///< set to true to stop (e.g. from SIGINT)
  std::function<void(const RunProgress&)> progress;  ///< called about every 0.25 s simulated
};

struct RunResult {
  Scenario scenario;  ///< as run (fully resolved)
  RunStatus status = RunStatus::kCompleted;
  std::string message;  ///< why it stopped early ("" if completed)
  /// A refused write of the CSV or the summary (disk full, file-size limit; "" if none): the
  /// outputs are incomplete, so the run fails (orbitank exits 3).
  std::string output_error;
  Metrics metrics;
  std::vector<Check> checks;
  PassivityMargins passivity;         ///< worst-interval margins, controller and true energy
  StatusCounts status_counts;         ///< ticks in each exceptional state
  std::vector<EventOutcome> events;   ///< the timed events and what they did (event_outcome.hpp)
  double wall_time = 0.0;             ///< [s]
  double trajectory_stretch = 1.0;    ///< planned / requested duration (limits)
  double trajectory_end = 0.0;        ///< [s]
  double omega_max = 0.0;             ///< stiffest elastic mode of the plant [rad/s]
  double omega_max_h = 0.0;           ///< omega_max x RK4 step
  int plant_substeps = 0;             ///< RK4 steps per control period
  std::vector<std::string> warnings;  ///< e.g. a plant step beyond RK4's accurate range
  /// What the plant and controller were built with, read back from them (applied_values.hpp).
  std::vector<std::pair<std::string, double>> applied;
  /// Why the motion cannot be executed (only when allowed; motion_check.hpp).
  std::string motion_problem;
  std::string out_dir, csv_path, summary_path, scenario_path;
  long csv_rows = 0;
  int njoints = 0;                 ///< joints of the robot (CSV columns _1.._n)
  std::vector<std::string> plots;  ///< PNG files written for this run (paths), see report/plots.hpp

  bool all_checks_pass() const;
  /// Completed and every threshold met.
  /// With thresholds.expect_unstable: the instability was shown (the evidence thresholds met,
  /// or the run diverged); the verdict then reads "UNSTABLE (expected)".
  bool passed() const {
    if (!output_error.empty()) return false;
    if (scenario.thresholds.expect_unstable && status == RunStatus::kDiverged) return true;
    return status == RunStatus::kCompleted && all_checks_pass();
  }
};

/// Robot of the scenario's model section (nominal, unperturbed), with the fixed-base variant
/// applied. Throws ConfigError naming the scenario file and key on any problem.
Robot BuildRobot(const Scenario& scenario);

/// The scenario's plant for this nominal robot, exactly as a run builds it: the scenario checked
/// against the robot, the random perturbation on the plant's copy, the scenario's plant options
/// (contacts placed at the TCP's start pose), the RK4 step from the stiffest elastic mode; reset
/// to rest at robot.q_home. result (optional) receives the plant step and its warnings.
std::unique_ptr<Plant> BuildPlant(const Scenario& scenario, const Robot& robot,
                                  RunResult* result = nullptr);

/// Everything RunScenario checks before its loop, without running: it builds the robot, the
/// plant, the controller and the motion exactly as a run does, so it throws the same ConfigError
/// RunScenario would (`orbitank check`).
void CheckScenario(const Scenario& scenario);
/// The planned desired TCP motion of the scenario (limits applied, stretched if they require).
Trajectory PlanTrajectory(const Scenario& scenario, const Robot& robot);

/// Runs the scenario. Throws ConfigError for a configuration that cannot be run (sizes that do
/// not match the robot, unknown frames, rejected gains); never throws once the loop started.
RunResult RunScenario(const Scenario& scenario, const RunOptions& options = RunOptions());

}  // namespace orbitank
