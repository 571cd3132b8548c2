// The timed events of a run: prepared at setup, applied and measured in the loop
// (event_schedule.hpp).
#include "event_schedule.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"

namespace orbitank {

double MaxOverEvents(const std::vector<EventOutcome>& events, double EventOutcome::*field) {
  double worst = EventOutcome::kNaN;
  for (const EventOutcome& e : events)
    if (e.applied && std::isfinite(e.*field))
      worst = std::isnan(worst) ? e.*field : std::max(worst, e.*field);
  return worst;
}

namespace {

constexpr double kSettle = 0.1;  // measured beyond the ramp / blend [s]

}  // namespace

EventSchedule::EventSchedule(const Scenario& s, const Controller& controller, double dt,
                             int njoints) {
  const ParamPath at = ScenarioPath(s);
  const long last = std::lround(s.duration / dt);
  const CascadeParams* cascade = CascadeOf(s);
  const double blend = cascade ? cascade->mode_blend_time : 0.0;
  order_.resize(s.events.size());
  std::iota(order_.begin(), order_.end(), std::size_t{0});
  for (std::size_t i = 0; i < s.events.size(); ++i) {
    const EventConfig& e = s.events[i];
    const ParamPath pe = at.Element("events", i);
    Entry entry;
    entry.change = e.ToChange();
    // (A wrench or a goal alone is the plant's / the trajectory's: scripted at setup, nothing
    // asked of the controller.)
    const std::string problem =
        entry.change.empty() ? std::string() : controller.ChangeProblem(entry.change);
    pe.Check(problem.empty(), "", "controller '", s.controller.type,
             "' cannot apply it: ", problem);
    // The first control tick at or after t (a tolerance for t given as a multiple of dt).
    entry.tick = std::max(0L, static_cast<long>(std::ceil(*e.t / dt - 1e-6)));
    pe.Check(entry.tick <= last, "t", *e.t, " s falls after the last control tick (",
             static_cast<double>(last) * dt, " s)");
    const ControllerChange& c = entry.change;
    double span = 0.0;
    if (c.set_stiffness || c.set_damping || c.set_nullspace) span = std::max(span, c.ramp_time);
    if (c.mode != ModeRequest::kKeep) span = std::max(span, blend);
    if (!e.goal.empty()) span = std::max(span, e.goal_duration);  // the whole move
    entry.window_ticks = std::lround((span + kSettle) / dt);
    entries_.push_back(entry);
    EventOutcome o;
    o.index = i;
    o.t = *e.t;
    o.window = static_cast<double>(entry.window_ticks) * dt;
    o.change = e.Describe();
    outcomes_.push_back(o);
  }
  std::stable_sort(order_.begin(), order_.end(), [&](std::size_t a, std::size_t b) {
    return entries_[a].tick < entries_[b].tick;
  });
  std::vector<Entry> sorted;
  for (std::size_t i : order_) sorted.push_back(entries_[i]);
  entries_ = sorted;
  for (std::size_t i = 0; i < entries_.size(); ++i)
    if (entries_[i].tick > 0) outcomes_[order_[i]].torque_jump_before = 0.0;
  u_prev_.setZero(njoints);
}

int EventSchedule::Apply(long k, Controller& controller) {
  int n = 0;
  while (next_ < entries_.size() && entries_[next_].tick == k) {
    if (!entries_[next_].change.empty()) controller.ApplyChange(entries_[next_].change);
    EventOutcome& o = outcomes_[order_[next_]];
    o.applied = true;
    ++next_;
    ++n;
  }
  applied_ += n;
  return n;
}

bool EventSchedule::RebasesStorage(long k) const {
  for (const Entry& e : entries_)
    if (e.tick == k && (e.change.tank != TankRequest::kKeep || e.change.mode != ModeRequest::kKeep))
      return true;  // a mode switch too: position mode has no storage, it returns with impedance
  return false;
}

void EventSchedule::Observe(long k, double t, const VectorX& u, const Vector3& e_p) {
  if (entries_.empty()) return;
  const double jump = have_prev_ && u.size() == u_prev_.size() && u.allFinite()
                          ? (u - u_prev_).cwiseAbs().maxCoeff()
                          : 0.0;
  const double err = e_p.norm();
  for (std::size_t i = 0; i < entries_.size(); ++i) {
    const Entry& e = entries_[i];
    EventOutcome& o = outcomes_[order_[i]];
    if (k >= e.tick - e.window_ticks && k < e.tick) {
      o.torque_jump_before = std::max(o.torque_jump_before, jump);
    } else if (k == e.tick && o.applied) {
      o.tick_time = t;
      o.torque_jump = jump;
      o.tcp_error = err;
      o.tcp_jump = 0.0;
    } else if (k > e.tick && k <= e.tick + e.window_ticks && o.applied) {
      o.torque_jump = std::max(o.torque_jump, jump);
      o.tcp_jump = std::max(o.tcp_jump, err - o.tcp_error);
    }
  }
  if (u_prev_.size() != u.size()) return;  // sized at setup
  u_prev_ = u;
  have_prev_ = true;
}

}  // namespace orbitank
