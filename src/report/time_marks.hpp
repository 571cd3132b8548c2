#pragma once
// Internal to the report library: the times worth a mark on a run's time axes - the plots' and
// the replay page's timeline: trajectory start and end, scripted wrenches, timed events, faults
// on and off, the fault supervisor's changes of state, contact on and off, the tank reaching
// epsilon, where a run stopped early.
#include <string>
#include <vector>

#include "log_columns.hpp"
#include "orbitank/scenario/runner.hpp"

namespace orbitank::report {

struct TimeMark {
  double t = 0.0;
  std::string label;
  bool fault = false;  ///< a fault, the supervisor reacting, an early stop: drawn in red
};

/// The log columns TimeMarks reads (the optional ones: absent for a controller without them).
std::vector<std::string> TimeMarkColumns();
std::vector<std::string> OptionalTimeMarkColumns();

/// The run's marks in time order; log has the columns above.
std::vector<TimeMark> TimeMarks(const RunResult& r, const LogColumns& log);

}  // namespace orbitank::report
