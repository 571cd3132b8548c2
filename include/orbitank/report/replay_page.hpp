// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// The 3D replay page of each run (docs/replay.md): <run dir>/replay.html and its data
// <run dir>/replay_data.js (replay_data.hpp); the page's script bundle (three.js, urdf-loader,
// uPlot; built from web/ by CMake with esbuild) is copied once into <report root>/assets/.
// The page works offline from file://. Without the bundle (node/npm absent at build time) the
// pages are still written and say how to build it; a run never fails because of its replay.
#include <string>
#include <vector>

#include "orbitank/scenario/runner.hpp"

namespace orbitank {

/// Where a run's replay page is (or would be) written.
std::string ReplayPagePath(const RunResult& run);

/// Folder holding the built bundle: $ORBITANK_REPLAY_ASSETS, else the build tree's web/ output.
std::string ReplayBundleDir();

/// Writes the replay page and data of every run that has a log, and copies the bundle into
/// root/assets/. Returns warnings (bundle missing, a log that cannot be read).
std::vector<std::string> WriteReplayPages(const std::vector<RunResult>& runs,
                                          const std::string& root);

}  // namespace orbitank
