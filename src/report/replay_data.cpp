// Replay data of a run: the geometry once, the logged samples decimated (replay_data.hpp).
#include "orbitank/report/replay_data.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "orbitank/common/error.hpp"
#include "orbitank/common/json_text.hpp"
#include "orbitank/scenario/cascade_scenario.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "time_marks.hpp"

namespace orbitank {
namespace {

std::string Num(double v, int digits = 9) { return JsonNumber(v, digits); }

/// "[item(0)<sep>item(1)...]"
template <class Item>
std::string JsonList(std::size_t n, const char* sep, Item item) {
  std::string o = "[";
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0) o += sep;
    o += item(i);
  }
  o += "]";
  return o;
}

std::string Vec(const Vector3& v) {
  return JsonList(3, ",", [&](std::size_t i) { return Num(v[static_cast<Eigen::Index>(i)]); });
}

std::string PoseJson(const Isometry3& X) {
  const Quaternion q(X.rotation());
  return "\"xyz\":" + Vec(X.translation()) + ",\"quat\":[" + Num(q.x()) + "," + Num(q.y()) + "," +
         Num(q.z()) + "," + Num(q.w()) + "]";
}

using report::LogColumns;
using Samples = LogColumns;

std::vector<std::string> ColumnNames(int njoints) {
  std::vector<std::string> c = {"t"};
  auto add = [&](const std::string& prefix, std::initializer_list<const char*> suffixes) {
    for (const char* x : suffixes) c.push_back(prefix + "_" + x);
  };
  for (int i = 1; i <= njoints; ++i) c.push_back("q_" + std::to_string(i));
  add("base_p", {"x", "y", "z"});
  add("base_quat", {"x", "y", "z", "w"});
  add("p", {"x", "y", "z"});
  add("p_des", {"x", "y", "z"});
  add("F_ext", {"fx", "fy", "fz"});
  c.insert(c.end(), {"e_p_norm", "tank_T", "passivity_margin"});
  return c;
}

std::string SeriesJson(const Samples& s, const std::string& name, int digits) {
  const auto& v = s[name];
  return JsonList(v.size(), ",", [&](std::size_t i) { return Num(v[i], digits); });
}

std::string GroupJson(const Samples& s, const std::vector<std::string>& names, int digits) {
  return JsonList(names.size(), ",\n",
                  [&](std::size_t i) { return SeriesJson(s, names[i], digits); });
}

std::string Names(const std::vector<std::string>& names) {
  return JsonList(names.size(), ",", [&](std::size_t i) { return JsonString(names[i]); });
}

std::string RobotJson(const Robot& robot, const std::string& urdf) {
  const Model& m = robot.model;
  std::string o = "{\"name\":" + JsonString(robot.name) +
                  ",\"floating\":" + (m.floating() ? "true" : "false") + ",\n\"joints\":";
  o += Names(m.joint_names) + ",\n\"bodies\":" + Names(m.body_names);
  // Every named frame on its body: the URDF link frames place the loaded URDF on the model.
  o += ",\n\"frames\":" + JsonList(m.frames.size(), ",\n", [&](std::size_t f) {
         const Frame& fr = m.frames[f];
         return "{\"name\":" + JsonString(fr.name) + ",\"body\":" + std::to_string(fr.body) + "," +
                PoseJson(fr.X_BF) + "}";
       });
  o += ",\n\"tcp_frame\":" + std::to_string(m.tcp_frame) + ",\n\"urdf\":" + JsonString(urdf) + "}";
  return o;
}

// A contact's drawing: "point" on its surface facing the robot, outward "normal", "radius".
std::string ContactJson(const char* kind, const Vector3& point, const Vector3& normal,
                        double radius) {
  const Vector3 n = normal.norm() > 0 ? Vector3(normal.normalized()) : Vector3(-1, 0, 0);
  return std::string("{\"kind\":") + JsonString(kind) + ",\"point\":" + Vec(point) +
         ",\"normal\":" + Vec(n) + ",\"radius\":" + Num(radius) + "}";
}

std::string SceneJson(const Scenario& sc, const Samples& s) {
  // Anchored contacts start at the TCP's first logged position (a frame other than the TCP is
  // drawn from there too: the replay has no other frame's start).
  const Vector3 p0(s["p_x"][0], s["p_y"][0], s["p_z"][0]);
  const auto at = [&](ContactAnchor a, const Vector3& p) {
    return a == ContactAnchor::kFrameStart ? Vector3(p0 + p) : p;
  };
  const PlantOptions& plant = sc.plant.options;
  std::vector<std::string> contacts;
  for (const WallContact& w : plant.walls)
    contacts.push_back(ContactJson("wall", at(w.anchor, w.point_W), w.normal_W, 0.0));
  if (plant.target.enabled) {
    const TargetBody& t = plant.target;
    const Vector3 centre = at(t.anchor, t.position_W), towards = p0 - centre;
    const Vector3 n = towards.norm() > 0 ? Vector3(towards.normalized()) : Vector3(-1, 0, 0);
    contacts.push_back(ContactJson("floating_target", centre + n * t.radius, n, t.radius));
  }
  std::string o =
      "{\"contacts\":" + JsonList(contacts.size(), ",", [&](std::size_t i) { return contacts[i]; });
  const EnergyTankParams* tank = ActiveTank(sc);
  const EnergyTankParams shown = tank != nullptr            ? *tank
                                 : CascadeOf(sc) != nullptr ? CascadeOf(sc)->impedance.tank
                                                            : EnergyTankParams();
  o += ",\n\"tank\":{\"enabled\":" + std::string(tank ? "true" : "false") +
       ",\"epsilon\":" + Num(shown.epsilon) + ",\"max\":" + Num(shown.max_energy) + "}}";
  return o;
}

std::string EventsJson(const RunResult& r, const Samples& s) {
  const std::vector<report::TimeMark> ev = report::TimeMarks(r, s);
  return JsonList(ev.size(), ",\n", [&](std::size_t i) {
    return "{\"t\":" + Num(ev[i].t) + ",\"label\":" + JsonString(ev[i].label) +
           (ev[i].fault ? ",\"fault\":true}" : "}");
  });
}

}  // namespace

std::string ReplayDataScript(const RunResult& run, const Robot& robot, const std::string& urdf) {
  const int n = robot.model.njoints;
  std::vector<std::string> optional = report::OptionalTimeMarkColumns();
  const std::vector<std::string> target_p = {"target_p_x", "target_p_y", "target_p_z"},
                                 target_quat = {"target_quat_x", "target_quat_y", "target_quat_z",
                                                "target_quat_w"};
  optional.insert(optional.end(), target_p.begin(), target_p.end());
  optional.insert(optional.end(), target_quat.begin(), target_quat.end());
  const Samples s =
      report::ReadLogColumns(run.csv_path, ColumnNames(n), optional, 1.0 / kReplayMaxRateHz);
  std::vector<std::string> q;
  for (int i = 1; i <= n; ++i) q.push_back("q_" + std::to_string(i));
  auto xyz = [](const std::string& p) {
    return std::vector<std::string>{p + "_x", p + "_y", p + "_z"};
  };
  const Scenario& sc = run.scenario;
  std::ostringstream o;
  o << "// orbitank replay data (docs/replay.md); generated, do not edit.\n"
    << "window.ORBITANK_REPLAY = {\"format\":1,\n\"run\":{\"name\":" << JsonString(sc.full_name())
    << ",\"description\":" << JsonString(sc.description)
    << ",\"status\":" << JsonString(Verdict(run)) << ",\"duration\":" << Num(sc.duration)
    << ",\"max_rate_hz\":" << Num(kReplayMaxRateHz) << "},\n"
    << "\"robot\":" << RobotJson(robot, urdf) << ",\n"
    << "\"scene\":" << SceneJson(sc, s) << ",\n"
    << "\"events\":" << EventsJson(run, s) << ",\n"
    << "\"series\":{\n\"t\":" << SeriesJson(s, "t", 9) << ",\n\"q\":" << GroupJson(s, q, 9)
    << ",\n\"base_p\":" << GroupJson(s, xyz("base_p"), 9) << ",\n\"base_quat\":"
    << GroupJson(s, {"base_quat_x", "base_quat_y", "base_quat_z", "base_quat_w"}, 9)
    << ",\n\"p\":" << GroupJson(s, xyz("p"), 9) << ",\n\"p_des\":" << GroupJson(s, xyz("p_des"), 9)
    << ",\n\"F_ext\":" << GroupJson(s, {"F_ext_fx", "F_ext_fy", "F_ext_fz"}, 6)
    << ",\n\"e_p_norm\":" << SeriesJson(s, "e_p_norm", 6)
    << ",\n\"tank_T\":" << SeriesJson(s, "tank_T", 6)
    << ",\n\"passivity_margin\":" << SeriesJson(s, "passivity_margin", 6);
  if (s.has("target_quat_w"))  // the floating target's logged pose
    o << ",\n\"target_p\":" << GroupJson(s, target_p, 9)
      << ",\n\"target_quat\":" << GroupJson(s, target_quat, 9);
  o << "}};\n";
  return o.str();
}

}  // namespace orbitank
