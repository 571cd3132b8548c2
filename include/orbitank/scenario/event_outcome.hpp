// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// What a run measured around each of its timed events (docs/scenarios.md#events): listed in
// summary.json, checked by thresholds.max_event_torque_jump / max_event_tcp_jump.
#include <cmath>
#include <limits>
#include <string>
#include <vector>

namespace orbitank {

struct EventOutcome {
  static constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
  std::size_t index = 0;    ///< position in the scenario's events list
  double t = 0.0;           ///< the event's time [s]
  double tick_time = kNaN;  ///< time of the control tick it was applied at [s] (NaN: not reached)
  double window = 0.0;      ///< length of the measured window after it [s] (ramp / blend + 0.1 s)
  std::string change;       ///< what it changes (EventConfig::Describe)
  bool applied = false;
  double torque_jump = kNaN;         ///< max_i |u_i(k) - u_i(k-1)| within the window [Nm]
  double torque_jump_before = kNaN;  ///< the same over as long a window before it [Nm]
  double tcp_error = kNaN;           ///< |p - p_d| at the event [m]
  double tcp_jump = kNaN;            ///< max growth of |p - p_d| in the window beyond tcp_error [m]
};

/// The largest value of a field over the applied events (NaN if none was applied).
double MaxOverEvents(const std::vector<EventOutcome>& events, double EventOutcome::*field);

}  // namespace orbitank
