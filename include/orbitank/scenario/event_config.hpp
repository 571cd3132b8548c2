// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// A timed event of a scenario (`events:`, docs/scenarios.md#events): at time t the run loop asks
// the controller to change what the event names (ControllerChange, interface/
// controller_change.hpp). Unsafe online steps go the controller's smooth way: stiffness, damping
// and null-space gains ramp over ramp_time (the tank pays the stiffness change as variable
// stiffness, docs/interpretation.md#gain-change), a mode switch blends over the cascade's
// mode_blend_time with the bumpless integrator preload.
#include <optional>
#include <string>
#include <vector>

#include "orbitank/common/param_visitor.hpp"
#include "orbitank/interface/controller_change.hpp"

namespace orbitank {

constexpr EnumTable<ModeRequest, 3> EnumNamesOf(ModeRequest) {
  return {{{"keep", ModeRequest::kKeep},
           {"impedance", ModeRequest::kImpedance},
           {"position", ModeRequest::kPosition}}};
}
constexpr EnumTable<TankRequest, 3> EnumNamesOf(TankRequest) {
  return {{{"keep", TankRequest::kKeep}, {"on", TankRequest::kOn}, {"off", TankRequest::kOff}}};
}

struct EventConfig {
  std::optional<double> t;            ///< [s], required
  std::vector<double> stiffness;      ///< empty = keep; 6 values [N/m, Nm/rad]
  std::vector<double> damping_ratio;  ///< empty = keep; 6 values
  double ramp_time = 0.2;             ///< [s]
  ModeRequest mode = ModeRequest::kKeep;
  TankRequest tank = TankRequest::kKeep;
  std::optional<double> nullspace_stiffness;  ///< [Nm/rad]
  std::optional<double> nullspace_damping;    ///< [Nm s/rad]
  std::vector<double> wrench;  ///< empty = keep; 6 values [N, Nm]: the TCP wrench from t on
  std::vector<double> goal;    ///< empty = keep; 3 values [m]: a new TCP goal from t on
  double goal_duration = 2.0;  ///< [s] of the move to the goal (minimum)

  template <class A>
  void Visit(A& a) {
    a("t", t, "s", "time of the event (required): applied at the first control tick at or after t");
    a("stiffness", stiffness, "N/m, Nm/rad",
      "new desired Cartesian stiffness [x y z r p y], ramped over ramp_time; empty = keep");
    a("damping_ratio", damping_ratio, "", "new damping ratios D_xi (6), ramped; empty = keep");
    a("mode", mode, "", "keep, impedance or position (blended over controller.mode_blend_time)");
    a("tank", tank, "", "keep, on or off: the energy tank (32)-(35) from this tick");
    a("nullspace_stiffness", nullspace_stiffness, "Nm/rad", "new K_n of (14), ramped; null = keep");
    a("nullspace_damping", nullspace_damping, "Nm s/rad", "new D_n of (14), ramped; null = keep");
    // Read after the gains it ramps: without one it has nothing to do.
    const bool ramps =
        !stiffness.empty() || !damping_ratio.empty() || nullspace_stiffness || nullspace_damping;
    if (a.Applies("ramp_time", ramps,
                  "applies to stiffness, damping_ratio and nullspace_* changes only (a mode "
                  "switch blends over controller.mode_blend_time)"))
      a("ramp_time", ramp_time, "s",
        "length of the C^1 ramp of stiffness, damping, null-space gains");
    a("wrench", wrench, "N, Nm",
      "external wrench at the TCP [fx fy fz tx ty tz] (world) from t until the next event with "
      "a wrench; zeros remove it; empty = keep");
    a("goal", goal, "m",
      "new TCP goal [x y z], an offset from the start as trajectory.position: the plan after t "
      "is replaced by a move there, blended from the reference at t; empty = keep");
    if (a.Applies("goal_duration", !goal.empty(), "applies to a goal change only"))
      a("goal_duration", goal_duration, "s",
        "duration of the move to the goal (stretched if a limit requires)");
  }
  /// t set, finite and >= 0; stiffness / damping ratio empty or 6 finite values (> 0; ratio <= 5);
  /// null-space gains >= 0; 0 < ramp_time <= 60 s; goal empty or 3 finite values, 0 <
  /// goal_duration <= 600 s; at least one change.
  void Validate(const ParamPath& at, const ParamContext& ctx = {}) const;
  /// What the controller is asked to do (a keep field stays unset; the wrench is the plant's).
  ControllerChange ToChange() const;
  /// One line for logs and summary.json, e.g. "stiffness [1600 ...] over 0.2 s; mode position".
  std::string Describe() const;
};

/// The TCP wrench the events script, as (start, duration, wrench) pulses: each wrench event's
/// wrench holds until the next one's (the last: to the end, duration < 0).
struct EventWrench {
  double start = 0.0, duration = -1.0;
  Vector6 wrench = Vector6::Zero();
};
std::vector<EventWrench> EventWrenches(const std::vector<EventConfig>& events);

/// The events against each other and the run: every t within the duration; two events that
/// change the same quantity (gains, null-space gains, mode, tank, wrench, goal) are at least the
/// earlier one's ramp (mode: mode_blend_time) apart, so no ramp is cut short. mode_blend_time < 0:
/// not known (another controller), checked as 0.
void ValidateEventTimes(const std::vector<EventConfig>& events, double duration,
                        double mode_blend_time, const ParamPath& at);

}  // namespace orbitank
