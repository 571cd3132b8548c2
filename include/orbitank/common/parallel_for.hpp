// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Runs independent jobs 0..count-1 on a few threads (dynamic scheduling: the next free thread
// takes the next index, so runs of different length balance). Results must be written by index
// into storage the caller owns, so the outcome does not depend on the scheduling order.
// Used by `orbitank run --jobs`, campaigns and the Python batch API.
#include <cstddef>
#include <functional>

namespace orbitank {

// Number of hardware threads (at least 1).
int HardwareJobs();

// Calls job(i) once for every i in [0, count) on min(jobs, count) threads (jobs <= 0: all cores).
// job may throw: the first exception (lowest index) is rethrown after all threads have joined,
// and the remaining jobs still run (one failing run does not lose the others).
void ParallelFor(std::size_t count, int jobs, const std::function<void(std::size_t)>& job);

}  // namespace orbitank
