// Timed events of a scenario: their schema rules and what they ask the controller
// (event_config.hpp, docs/scenarios.md#events).
#include "orbitank/scenario/event_config.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace orbitank {

namespace {

Vector6 ToVector6(const std::vector<double>& v) { return Eigen::Map<const Vector6>(v.data()); }

void CheckSix(const ParamPath& at, const char* key, const std::vector<double>& v, double hi) {
  if (v.empty()) return;
  at.Check(v.size() == 6, key, "needs 6 values [x y z r p y] (or none to keep), got ", v.size());
  for (std::size_t i = 0; i < v.size(); ++i)
    at.Check(std::isfinite(v[i]) && v[i] > 0.0 && v[i] <= hi, key, "value ", i + 1,
             " must be in (0, ", hi, "], got ", v[i]);
}

void CheckGain(const ParamPath& at, const char* key, const std::optional<double>& v) {
  if (v) at.Check(std::isfinite(*v) && *v >= 0.0, key, "must be finite and >= 0, got ", *v);
}

std::string List(const std::vector<double>& v) {
  std::ostringstream o;
  o << "[";
  for (std::size_t i = 0; i < v.size(); ++i) o << (i ? " " : "") << v[i];
  o << "]";
  return o.str();
}

}  // namespace

void EventConfig::Validate(const ParamPath& at, const ParamContext&) const {
  at.Check(t.has_value(), "t", "is required (the event's time in s)");
  at.Check(std::isfinite(*t) && *t >= 0.0, "t", "must be finite and >= 0 s, got ", *t);
  CheckSix(at, "stiffness", stiffness, 1e6);
  CheckSix(at, "damping_ratio", damping_ratio, 5.0);
  CheckGain(at, "nullspace_stiffness", nullspace_stiffness);
  CheckGain(at, "nullspace_damping", nullspace_damping);
  at.Check(std::isfinite(ramp_time) && ramp_time > 0.0 && ramp_time <= 60.0, "ramp_time",
           "must be in (0, 60] s (a step of a gain is not safe online), got ", ramp_time);
  if (!wrench.empty()) {
    at.Check(wrench.size() == 6, "wrench", "needs 6 values [fx fy fz tx ty tz], got ",
             wrench.size());
    for (std::size_t i = 0; i < 6; ++i)
      at.Check(std::isfinite(wrench[i]), "wrench", "value ", i + 1, " must be finite");
  }
  if (!goal.empty()) {
    at.Check(goal.size() == 3, "goal", "needs 3 values [x y z] (an offset in m), got ",
             goal.size());
    for (std::size_t i = 0; i < 3; ++i)
      at.Check(std::isfinite(goal[i]), "goal", "value ", i + 1, " must be finite");
    at.Check(std::isfinite(goal_duration) && goal_duration > 0.0 && goal_duration <= 600.0,
             "goal_duration", "must be in (0, 600] s, got ", goal_duration);
  }
  at.Check(!ToChange().empty() || !wrench.empty() || !goal.empty(), "",
           "changes nothing (set stiffness, damping_ratio, mode, tank, nullspace_*, wrench or "
           "goal)");
}

ControllerChange EventConfig::ToChange() const {
  ControllerChange c;
  c.set_stiffness = stiffness.size() == 6;
  if (c.set_stiffness) c.stiffness = ToVector6(stiffness);
  c.set_damping = damping_ratio.size() == 6;
  if (c.set_damping) c.damping_ratio = ToVector6(damping_ratio);
  c.ramp_time = ramp_time;
  c.mode = mode;
  c.tank = tank;
  c.set_nullspace = nullspace_stiffness.has_value() || nullspace_damping.has_value();
  // A gain left null keeps its value: the controller fills it in (negative = keep).
  c.nullspace_stiffness = nullspace_stiffness.value_or(-1.0);
  c.nullspace_damping = nullspace_damping.value_or(-1.0);
  return c;
}

std::string EventConfig::Describe() const {
  std::ostringstream o;
  const char* sep = "";
  auto part = [&](const std::string& s) {
    o << sep << s;
    sep = "; ";
  };
  const std::string ramp = " over " + [&] {
    std::ostringstream r;
    r << ramp_time;
    return r.str();
  }() + " s";
  if (!stiffness.empty()) part("stiffness " + List(stiffness) + ramp);
  if (!damping_ratio.empty()) part("damping_ratio " + List(damping_ratio) + ramp);
  if (mode != ModeRequest::kKeep) part(std::string("mode ") + EnumName(mode));
  if (tank != TankRequest::kKeep) part(std::string("tank ") + EnumName(tank));
  if (nullspace_stiffness) part("nullspace_stiffness " + List({*nullspace_stiffness}) + ramp);
  if (nullspace_damping) part("nullspace_damping " + List({*nullspace_damping}) + ramp);
  if (!wrench.empty()) part("wrench " + List(wrench));
  if (!goal.empty()) part("goal " + List(goal) + " in " + List({goal_duration}) + " s");
  return o.str();
}

std::vector<EventWrench> EventWrenches(const std::vector<EventConfig>& events) {
  std::vector<EventWrench> out;
  for (const EventConfig& e : events)
    if (e.wrench.size() == 6) out.push_back({*e.t, -1.0, ToVector6(e.wrench)});
  std::stable_sort(out.begin(), out.end(),
                   [](const EventWrench& a, const EventWrench& b) { return a.start < b.start; });
  for (std::size_t i = 0; i + 1 < out.size(); ++i)
    out[i].duration = out[i + 1].start - out[i].start;
  return out;
}

void ValidateEventTimes(const std::vector<EventConfig>& events, double duration,
                        double mode_blend_time, const ParamPath& at) {
  for (std::size_t j = 0; j < events.size(); ++j) {
    const EventConfig& b = events[j];
    const ParamPath pb = at.Element("events", j);
    pb.Check(*b.t <= duration, "t", *b.t, " s is after the end of the run (duration ", duration,
             " s)");
    for (std::size_t i = 0; i < events.size(); ++i) {
      const EventConfig& a = events[i];
      if (i == j || *a.t > *b.t || (*a.t == *b.t && i > j)) continue;  // a: the earlier one
      const double gap = *b.t - *a.t;
      const ControllerChange ca = a.ToChange(), cb = b.ToChange();
      auto clash = [&](bool both, double span, const char* what) {
        pb.Check(!both || gap >= span, "t", "changes ", what, " ", gap, " s after events[", i,
                 "] (t = ", *a.t, " s), within its ramp of ", span,
                 " s: the first change would be cut short");
      };
      clash((ca.set_stiffness || ca.set_damping) && (cb.set_stiffness || cb.set_damping),
            std::max(a.ramp_time, 1e-12), "the stiffness / damping");
      clash(ca.set_nullspace && cb.set_nullspace, std::max(a.ramp_time, 1e-12),
            "the null-space gains");
      clash(ca.mode != ModeRequest::kKeep && cb.mode != ModeRequest::kKeep,
            std::max(mode_blend_time, 1e-12), "the mode");
      clash(ca.tank != TankRequest::kKeep && cb.tank != TankRequest::kKeep, 1e-12, "the tank");
      clash(!a.wrench.empty() && !b.wrench.empty(), 1e-12, "the wrench");
      clash(!a.goal.empty() && !b.goal.empty(), 1e-12, "the goal");
    }
  }
}

}  // namespace orbitank
