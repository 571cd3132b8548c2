#pragma once
// Internal to the runner: the objects of one run, built from the scenario before the loop: the
// nominal robot (the controller's), the perturbed plant and its step, the controller chosen by
// the scenario and the planned (executable) trajectory. Everything here may throw ConfigError;
// nothing after it does.
#include <memory>

#include "event_schedule.hpp"
#include "orbitank/interface/controller.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/metrics.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario.hpp"
#include "orbitank/scenario/trajectory.hpp"
#include "passivity_probe.hpp"

namespace orbitank {

struct RunSetup {
  Robot robot;                               ///< nominal (unperturbed)
  Isometry3 X_tcp0 = Isometry3::Identity();  ///< TCP start pose on the nominal model at rest
  std::unique_ptr<Plant> plant;              ///< perturbed copy of the robot, reset to rest
  std::unique_ptr<Controller> controller;
  std::unique_ptr<Trajectory> trajectory;
  StepInfo step;  ///< the step's geometry (trajectory kind step)
  EventSchedule events;  ///< the timed events at their ticks
};

/// Builds the run in the order robot, plant, controller, events, trajectory (the first invalid
/// key throws). Fills the result's plant step (omega_max, substeps, warnings) and motion_problem.
RunSetup BuildRunSetup(const Scenario& s, RunResult* result);

/// The true-energy probe of the run: the drives as the controller's torque loop (11) shapes
/// them (Controller::TorqueLoopGains; unshaped for a controller without one).
PassivityProbe MakePassivityProbe(const RunSetup& setup);

}  // namespace orbitank
