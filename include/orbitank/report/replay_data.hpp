// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The data of a run's 3D replay page (docs/replay.md), as a JavaScript file that sets the global
// window.ORBITANK_REPLAY (file:// pages may not fetch() local files, but may load a <script>):
//   robot    the URDF text, the URDF link frames on the model's bodies and the TCP frame - once
//   scene    contact surfaces / target body, tank bounds
//   events   times marked on the timeline (trajectory, wrenches, contact, tank, early stop)
//   series   the logged samples, column-wise, decimated to at most kReplayMaxRateHz: time, joint
//            angles, base pose, TCP actual and desired, position error, tank energy, passivity
//            margin, external force
#include <string>

#include "orbitank/robot/robot.hpp"
#include "orbitank/scenario/runner.hpp"

namespace orbitank {

/// Highest sample rate of the replay data [Hz] (the page interpolates in between).
constexpr double kReplayMaxRateHz = 200.0;

/// The replay data of a completed or stopped run, read back from its CSV (run.csv_path).
/// `robot` is the robot the run used (BuildRobot of its scenario), `urdf` its URDF text.
/// Throws ConfigError if the CSV cannot be read or lacks a column the page needs.
std::string ReplayDataScript(const RunResult& run, const Robot& robot, const std::string& urdf);

}  // namespace orbitank
