#include "time_marks.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/enum_names.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"

namespace orbitank::report {
namespace {

std::string FaultName(std::size_t i, const Fault& f) {
  std::string o = "fault " + std::to_string(i) + " " + EnumName(f.kind);
  if (!IsActuatorFault(f.kind)) o.append(" ").append(EnumName(f.channel));
  if (f.joint > 0) o.append(" joint ").append(std::to_string(f.joint));
  return o;
}

/// What the scenario scheduled, and the timed events where they were applied.
void ScenarioMarks(const RunResult& r, std::vector<TimeMark>* m) {
  const Scenario& sc = r.scenario;
  if (sc.trajectory.kind != TrajectoryKind::kHold) {
    m->push_back({sc.trajectory.start, "trajectory start"});
    if (r.trajectory_end > sc.trajectory.start) m->push_back({r.trajectory_end, "trajectory end"});
  }
  for (const ExternalWrenchScript& w : sc.plant.options.wrenches) {
    m->push_back({w.start, std::string("wrench ") + EnumName(w.kind) + " on"});
    if (w.kind == WrenchProfile::kPulse) m->push_back({w.start + w.duration, "wrench off"});
  }
  for (const EventOutcome& e : r.events)
    if (e.applied)
      m->push_back({e.tick_time, "event " + std::to_string(e.index) + ": " + e.change});
  for (std::size_t i = 0; i < sc.faults.size(); ++i) {
    const Fault& f = sc.faults[i];
    m->push_back({f.start, FaultName(i, f) + " on", true});
    if (f.duration) m->push_back({f.start + *f.duration, FaultName(i, f) + " off", true});
  }
}

/// Onsets and ends of contact: where |F_ext| crosses 0.5 N (at most 20 marks).
void ContactMarks(const LogColumns& s, std::vector<TimeMark>* m) {
  bool on = false;
  int marks = 0;
  for (std::size_t i = 0; i < s.size() && marks < 20; ++i) {
    const double f = std::hypot(s["F_ext_fx"][i], s["F_ext_fy"][i], s["F_ext_fz"][i]);
    if (std::isfinite(f) && (f > 0.5) != on) {
      on = !on;
      m->push_back({s["t"][i], on ? "contact force on" : "contact force off"});
      ++marks;
    }
  }
}

/// The fault supervisor's changes of state (docs/controllers.md#supervisor), at most 20.
void SupervisorMarks(const LogColumns& s, std::vector<TimeMark>* m) {
  if (!s.has("supervisor_state")) return;
  const auto& state = s["supervisor_state"];
  double last = 0.0;
  int marks = 0;
  for (std::size_t i = 0; i < s.size() && marks < 20; ++i) {
    if (!std::isfinite(state[i]) || state[i] == last) continue;
    last = state[i];
    const char* name = last == 1.0 ? "degraded" : last == 2.0 ? "safe hold" : "nominal";
    m->push_back({s["t"][i], std::string("supervisor: ") + name, last != 0.0});
    ++marks;
  }
}

}  // namespace

std::vector<std::string> TimeMarkColumns() { return {"F_ext_fx", "F_ext_fy", "F_ext_fz"}; }

std::vector<std::string> OptionalTimeMarkColumns() { return {"tank_T", "supervisor_state"}; }

std::vector<TimeMark> TimeMarks(const RunResult& r, const LogColumns& log) {
  std::vector<TimeMark> m;
  ScenarioMarks(r, &m);
  ContactMarks(log, &m);
  SupervisorMarks(log, &m);
  if (const EnergyTankParams* tank = ActiveTank(r.scenario); tank && log.has("tank_T")) {
    for (std::size_t i = 0; i < log.size(); ++i) {
      if (log["tank_T"][i] <= tank->epsilon) {
        m.push_back({log["t"][i], "tank at epsilon"});
        break;
      }
    }
  }
  const double t_end = log["t"].back();
  if (!r.message.empty()) m.push_back({t_end, "stopped: " + r.message, true});
  // Nothing after the log's end (a fault scheduled after an early stop).
  std::erase_if(m, [&](const TimeMark& x) { return !(x.t <= t_end + 1e-9); });
  std::stable_sort(m.begin(), m.end(),
                   [](const TimeMark& a, const TimeMark& b) { return a.t < b.t; });
  return m;
}

}  // namespace orbitank::report
