// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Is the planned motion executable within the run? (docs/scenarios.md, "Verdict".) Two reasons
// it may not be: the joint velocity limits stretched it so that it ends after `duration`, or a
// target pose lies outside the reachable workspace (inverse kinematics on the nominal model, base
// held at its start pose, joints within their limits). `check` and `run` reject such a scenario
// (ConfigError naming the reason) unless thresholds.allow_unexecutable_motion is set; then the
// reason is reported in summary.json ("motion_problem") and the run goes ahead.
#include <string>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/scenario.hpp"
#include "orbitank/scenario/trajectory.hpp"

namespace orbitank {

/// Closest the TCP gets to a pose with the joints within their limits, from q_joints0.
struct ReachResult {
  double position_error = 0.0;     ///< [m]
  double orientation_error = 0.0;  ///< [rad]
};
ReachResult ClosestReach(const Robot& robot, ConstRefVectorX q_joints0, const Isometry3& target);

/// "" if the motion can be executed; else why not (one sentence, with the numbers).
std::string MotionProblem(const Scenario& s, const Robot& robot, const Trajectory& traj);

/// Throws ConfigError with MotionProblem unless it is "" or the scenario allows it.
void RequireExecutableMotion(const Scenario& s, const Robot& robot, const Trajectory& traj);

}  // namespace orbitank
