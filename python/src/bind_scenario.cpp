// Scenarios from Python: loading (built-in name, YAML file, dict), the planned reference
// trajectory, running them as the CLI does (RunScenario; the GIL released, several on threads)
// and campaigns (RunCampaign). The package's scenarios.py turns the results into metrics dicts
// and time series of numpy arrays.
#include "orbitank/campaign/campaign_metrics.hpp"
#include "orbitank/campaign/campaign_runner.hpp"
#include "orbitank/common/error.hpp"
#include "orbitank/common/parallel_for.hpp"
#include "orbitank/scenario/run_summary.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "orbitank/scenario/trajectory.hpp"
#include "py_common.hpp"
#include "py_controller.hpp"
#include "py_interrupt.hpp"
#include "py_params.hpp"
#include "py_plant.hpp"
#include "py_scenario_dict.hpp"
#include "run_setup.hpp"

namespace orbitank::python {
namespace {

/// A Scenario from a Scenario, a dict, or a name/path with at most one variant ("name/variant"
/// picks one).
Scenario ScenarioArg(py::handle arg, const std::vector<std::string>& sets) {
  if (py::isinstance<Scenario>(arg)) {
    if (!sets.empty()) throw py::value_error("sets: only with a scenario name or path");
    return arg.cast<Scenario>();
  }
  if (py::isinstance<py::dict>(arg)) {
    if (!sets.empty()) throw py::value_error("sets: put the keys into the dict");
    return ScenarioFromDict(arg);
  }
  std::string name = arg.cast<std::string>(), variant;
  std::vector<Scenario> all;
  const auto slash = name.rfind('/');
  try {
    all = LoadScenario(name, sets);
  } catch (const ConfigError&) {
    if (slash == std::string::npos) throw;
    variant = name.substr(slash + 1);
    all = LoadScenario(name.substr(0, slash), sets);
  }
  std::string names;
  for (const auto& s : all) {
    if (s.variant == variant || all.size() == 1) return s;
    names += (names.empty() ? "" : ", ") + s.full_name();
  }
  throw py::value_error(name + ": has variants, name one (" + names + ")");
}

py::array_t<double> ReferenceRow(const PoseReference& r) {
  py::array_t<double> out(19);
  double* d = out.mutable_data();
  const double head[7] = {r.p.x(), r.p.y(), r.p.z(), r.q.x(), r.q.y(), r.q.z(), r.q.w()};
  std::copy(head, head + 7, d);
  std::copy(r.v.data(), r.v.data() + 6, d + 7);
  std::copy(r.a.data(), r.a.data() + 6, d + 13);
  return out;
}

void BindScenarioClass(py::module_& m) {
  py::class_<Scenario>(m, "Scenario",
                       "One experiment (docs/scenarios.md), fully resolved. load_scenario and "
                       "scenario_from_dict make them; to_yaml() gives the file that repeats it.")
      .def_readonly("name", &Scenario::name)
      .def_readonly("variant", &Scenario::variant)
      .def_property_readonly("full_name", &Scenario::full_name)
      .def_readonly("description", &Scenario::description)
      .def_readonly("figure", &Scenario::figure)
      .def_readonly("duration", &Scenario::duration)
      .def_readonly("seed", &Scenario::seed)
      .def_readonly("source", &Scenario::source)
      .def_property_readonly("controller_type", [](const Scenario& s) { return s.controller.type; })
      .def_property_readonly("control_rate_hz",
                             [](const Scenario& s) { return s.controller.rate_hz; })
      .def("to_yaml", &ScenarioToYaml)
      .def("build_robot", &BuildRobot,
           "The scenario's nominal robot (model section, q_init as q_home).")
      .def("check", &CheckScenario, "Raises ConfigError where `orbitank check` would.")
      .def("__repr__", [](const Scenario& s) {
        return "<orbitank.Scenario '" + s.full_name() + "' " + std::to_string(s.duration) +
               " s, controller '" + s.controller.type + "', from " + s.source + ">";
      });
  m.def(
      "load_scenario",
      [](const std::string& name, const std::vector<std::string>& sets) {
        return LoadScenario(name, sets);
      },
      py::arg("name_or_path"), py::arg("sets") = std::vector<std::string>(),
      "A built-in scenario by name or a YAML file: one Scenario per variant. sets: 'key=value' "
      "overrides (as --set).");
  m.def(
      "scenario_from_dict", [](py::handle d) { return ScenarioFromDict(d); }, py::arg("dict"),
      "A scenario from a dict of scenario keys (extends: NAME_OR_PATH starts from another).");
  m.def("builtin_scenarios", &BuiltinScenarioNames);
  m.def("scenario_schema", &ScenarioSchemaMarkdown, "Every scenario key as a Markdown table.");
}

void BindTrajectory(py::module_& m) {
  py::class_<Trajectory>(m, "Trajectory", "The planned desired TCP motion of a scenario.")
      .def(
          "evaluate",
          [](const Trajectory& t, double time) {
            PoseReference r;
            t.Evaluate(time, &r);
            return ReferenceRow(r);
          },
          py::arg("t"),
          "(19,) = [p (3), quat xyzw (4), V_D (6), A_D (6)] at time t (the rollout reference row).")
      .def_property_readonly("end_time", &Trajectory::end_time)
      .def_property_readonly("stretch", &Trajectory::stretch)
      .def("__repr__", [](const Trajectory& t) {
        return "<orbitank.Trajectory " + std::to_string(t.segments().size()) +
               " segments, ends at t=" + std::to_string(t.end_time()) + " s>";
      });
  m.def(
      "plan_trajectory", [](const Scenario& s) { return PlanTrajectory(s, BuildRobot(s)); },
      py::arg("scenario"),
      "The scenario's reference as the runner plans it (limits applied, stretched if needed).");
}

/// The objects of one run as the runner builds them (BuildRunSetup, src/scenario/run_setup),
/// for a closed loop written in Python.
struct ScenarioSetup {
  Robot robot;
  std::unique_ptr<Plant> plant;
  std::unique_ptr<PyController> controller;
  std::unique_ptr<Trajectory> trajectory;
};

ScenarioSetup BuildSetup(const Scenario& s) {
  RunResult info;
  RunSetup run = BuildRunSetup(s, &info);
  ScenarioSetup out;
  out.robot = std::move(run.robot);
  out.plant = std::move(run.plant);
  out.controller = WrapController(std::move(run.controller), s.controller, out.robot);
  out.trajectory = std::move(run.trajectory);
  return out;
}

void BindSetup(py::module_& m) {
  using RO = py::return_value_policy;
  py::class_<ScenarioSetup>(m, "ScenarioSetup",
                            "A scenario's robot, plant (at rest), controller and planned "
                            "trajectory, built as the runner builds them: drive them tick by "
                            "tick from Python (docs/python.md#closed-loop).")
      .def(py::init([](py::handle s) { return BuildSetup(ScenarioArg(s, {})); }),
           py::arg("scenario"))
      .def_property_readonly(
          "robot", [](const ScenarioSetup& x) -> const Robot& { return x.robot; },
          RO::reference_internal)
      .def_property_readonly(
          "plant", [](const ScenarioSetup& x) -> Plant& { return *x.plant; },
          RO::reference_internal)
      .def_property_readonly(
          "controller", [](const ScenarioSetup& x) -> PyController& { return *x.controller; },
          RO::reference_internal)
      .def_property_readonly(
          "trajectory", [](const ScenarioSetup& x) -> const Trajectory& { return *x.trajectory; },
          RO::reference_internal)
      .def("__repr__", [](const ScenarioSetup& x) {
        return "<orbitank.ScenarioSetup '" + x.robot.name + "', controller '" + x.controller->type +
               "', trajectory to t=" + std::to_string(x.trajectory->end_time()) + " s>";
      });
}

py::dict ResultDict(const RunResult& r) {
  py::dict d;
  d["name"] = r.scenario.full_name();
  d["status"] = ToString(r.status);
  d["message"] = r.message;
  d["passed"] = r.passed();
  d["verdict"] = Verdict(r);  // "UNSTABLE (expected)" for a confirmed expect_unstable run
  py::dict metrics;  // the summary's metrics, then the campaign's (margins, status counts)
  for (const auto& nm : MetricValues(r.metrics)) metrics[py::str(nm.name)] = nm.value;
  for (const auto& [k, v] : CampaignMetrics(r))
    if (!metrics.contains(k)) metrics[py::str(k)] = v;
  metrics["ticks"] = r.metrics.ticks;
  d["metrics"] = metrics;
  py::list checks;
  for (const auto& c : r.checks)
    checks.append(py::dict(py::arg("metric") = c.metric, py::arg("op") = c.op,
                           py::arg("value") = c.value, py::arg("limit") = c.limit,
                           py::arg("pass") = c.pass));
  d["checks"] = checks;
  d["summary_json"] = SummaryJson(r);
  d["csv_path"] = r.csv_path;
  d["out_dir"] = r.out_dir;
  d["warnings"] = r.warnings;
  d["wall_time"] = r.wall_time;
  return d;
}

/// Runs the scenarios on `jobs` threads; a run that cannot start gives its ConfigError message
/// (status "error") and the others still run.
py::list RunScenarios(py::handle scenarios, const std::vector<std::string>& out_dirs, int jobs) {
  std::vector<Scenario> list;
  for (const auto& s : scenarios) list.push_back(ScenarioArg(s, {}));
  if (out_dirs.size() != list.size()) throw py::value_error("out_dirs: one per scenario");
  std::vector<RunResult> results(list.size());
  std::vector<std::string> errors(list.size());
  RunInterruptible([&](const std::atomic<bool>* interrupt) {
    ParallelFor(list.size(), jobs, [&](std::size_t i) {
      try {
        RunOptions o;
        o.out_dir = out_dirs[i];
        o.interrupt = interrupt;
        results[i] = RunScenario(list[i], o);
      } catch (const std::exception& e) {
        errors[i] = e.what();
      }
    });
  });
  py::list out;
  for (std::size_t i = 0; i < list.size(); ++i) {
    if (errors[i].empty()) {
      out.append(ResultDict(results[i]));
    } else {
      out.append(py::dict(py::arg("name") = list[i].full_name(), py::arg("status") = "error",
                          py::arg("message") = errors[i], py::arg("passed") = false,
                          py::arg("verdict") = "error"));
    }
  }
  return out;
}

}  // namespace

void BindCampaign(py::module_& m);

void BindScenario(py::module_& m) {
  BindScenarioClass(m);
  BindTrajectory(m);
  BindSetup(m);
  m.def("scenario", &ScenarioArg, py::arg("scenario"), py::arg("sets") = std::vector<std::string>(),
        "One Scenario from a Scenario, a dict of scenario keys, or a built-in name / YAML path "
        "with one variant ('name/variant' picks one; sets: 'key=value' overrides).");
  m.def("_run_scenarios", &RunScenarios, py::arg("scenarios"), py::arg("out_dirs"),
        py::arg("jobs") = 0);
  BindCampaign(m);
}

}  // namespace orbitank::python
