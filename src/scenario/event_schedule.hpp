#pragma once
// Internal to the runner: the scenario's timed events, prepared at setup (the tick each falls
// on, the controller's change, the window its effect is measured over) and applied by the loop
// at their tick (docs/scenarios.md#events). Apply and Observe allocate nothing.
#include <cstddef>
#include <vector>

#include "orbitank/interface/controller.hpp"
#include "orbitank/scenario/event_outcome.hpp"
#include "orbitank/scenario/scenario.hpp"

namespace orbitank {

class EventSchedule {
 public:
  EventSchedule() = default;
  /// The events of s at the control period dt, each accepted by the controller (ConfigError
  /// naming events[i] if it refuses, or if t falls after the last tick).
  EventSchedule(const Scenario& s, const Controller& controller, double dt, int njoints);

  /// Applies the events of tick k (in list order) to the controller; returns how many.
  int Apply(long k, Controller& controller);
  /// The tick k's motor torques and TCP error into the events' windows. Allocation-free.
  void Observe(long k, double t, const VectorX& u, const Vector3& e_p);
  /// Events applied so far (the run log's `event` column).
  int applied() const { return applied_; }
  /// Some event of tick k re-bases the storage (the tank switched: V1 of (38) <-> V of (31); the
  /// mode switched: position mode has none).
  bool RebasesStorage(long k) const;
  const std::vector<EventOutcome>& outcomes() const { return outcomes_; }

 private:
  struct Entry {
    long tick = 0;
    long window_ticks = 0;
    ControllerChange change;
  };
  std::vector<Entry> entries_;          ///< sorted by tick (stable: list order within a tick)
  std::vector<EventOutcome> outcomes_;  ///< by list index
  std::vector<std::size_t> order_;      ///< entries_[i] is events[order_[i]]
  std::size_t next_ = 0;
  int applied_ = 0;
  VectorX u_prev_;
  bool have_prev_ = false;
};

}  // namespace orbitank
