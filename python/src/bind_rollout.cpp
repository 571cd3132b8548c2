// The batch API (Plant.run: N ticks in C++ with the GIL released, logged signals as numpy
// arrays) and batched rollouts in the spirit of MuJoCo's rollout: many independent runs
// (initial states, plant/controller parameters, command or reference sequences) on threads
// through ParallelFor, returning (runs x steps x width) arrays. Runs share nothing, so the results
// are bit-identical whatever the thread count; a run that fails (bad parameters, diverged plant)
// reports its message and NaN rows, the other runs are kept.
#include <cmath>
#include <limits>
#include <optional>

#include "orbitank/common/parallel_for.hpp"
#include "orbitank/scenario/controller_registry.hpp"
#include "py_common.hpp"
#include "py_controller.hpp"
#include "py_interrupt.hpp"
#include "py_plant.hpp"
#include "py_scenario_dict.hpp"
#include "sim_loop.hpp"

namespace orbitank::python {
namespace {

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// Arrays for every signal, shape (lead..., steps, width) (width 1: no last axis); `buffers`
/// receives one SignalBuffers per run.
py::dict AllocateSignals(const Model& model, std::optional<long> runs, long steps,
                         std::vector<SignalBuffers>* buffers) {
  py::dict out;
  const long count = runs.value_or(1);
  buffers->assign(static_cast<std::size_t>(count), SignalBuffers());
  for (const auto& s : Signals(model)) {
    std::vector<py::ssize_t> shape;
    if (runs) shape.push_back(*runs);
    shape.push_back(steps);
    if (s.width > 1) shape.push_back(s.width);
    Array a(shape);
    double* base = a.mutable_data();
    for (long r = 0; r < count; ++r)
      (*buffers)[static_cast<std::size_t>(r)].push_back(base + r * steps * s.width);
    out[s.name.c_str()] = a;
  }
  return out;
}

/// Checks an optional per-tick input of shape (steps, width) or (runs, steps, width).
std::optional<Array> TickArray(py::handle obj, const char* name, long steps, int want_width,
                               bool batched, long* runs) {
  if (obj.is_none()) return std::nullopt;
  Array a = Array::ensure(obj);
  if (!a) throw py::type_error(std::string(name) + ": expected an array of numbers");
  const int lead = batched && a.ndim() == 3 ? 1 : 0;
  const bool ok = a.ndim() == 2 + lead && a.shape(lead) == steps &&
                  (want_width < 0 ? (a.shape(lead + 1) == 7 || a.shape(lead + 1) == 13 ||
                                     a.shape(lead + 1) == 19)
                                  : a.shape(lead + 1) == want_width);
  if (!ok)
    throw py::value_error(
        std::string(name) + ": expected shape (" + (batched ? "[runs,] " : "") +
        std::to_string(steps) + ", " +
        (want_width < 0 ? std::string("7, 13 or 19") : std::to_string(want_width)) + ")");
  if (want_width < 0) {  // Cartesian references: unit quaternions (converted as the runner does)
    const py::ssize_t width = a.shape(lead + 1), rows = a.size() / width;
    for (py::ssize_t i = 0; i < rows; ++i) {
      const double* q = a.data() + i * width + 3;
      if (!(std::abs(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]) - 1.0) <
            1e-9))
        throw py::value_error(std::string(name) + ": row " + std::to_string(i) +
                              " has no unit quaternion");
    }
  }
  if (lead) {
    if (*runs >= 0 && *runs != a.shape(0))
      throw py::value_error(std::string(name) + ": " + std::to_string(a.shape(0)) +
                            " runs, other arguments have " + std::to_string(*runs));
    *runs = a.shape(0);
  }
  return a;
}

TickInputs InputsOf(const std::optional<Array>& commands, const std::optional<Array>& reference,
                    long run, long steps, int n) {
  TickInputs in;
  if (commands) in.commands = commands->data() + (commands->ndim() == 3 ? run * steps * n : 0);
  if (reference) {
    in.ref_width = static_cast<int>(reference->shape(reference->ndim() - 1));
    in.reference = reference->data() + (reference->ndim() == 3 ? run * steps * in.ref_width : 0);
  }
  return in;
}

py::dict PlantRun(Plant& plant, long steps, PyController* controller, py::handle commands,
                  py::handle reference) {
  if (steps < 0) throw py::value_error("steps must be >= 0");
  const int n = plant.model().njoints;
  long runs = -1;
  const auto cmd_in = TickArray(commands, "commands", steps, n, false, &runs);
  const auto ref_in = TickArray(reference, "reference", steps, -1, false, &runs);
  if (controller == nullptr && !cmd_in)
    throw py::value_error("run: give a controller or open-loop commands");
  if (controller != nullptr && cmd_in)
    throw py::value_error("run: commands are for an open loop (controller=None)");
  if (controller != nullptr) CheckSize("controller joints", controller->cmd.u.size(), n);
  std::vector<SignalBuffers> buffers;
  py::dict out = AllocateSignals(plant.model(), std::nullopt, steps, &buffers);
  Measurement meas;
  meas.Resize(n);
  Command own;
  own.Resize(n);
  LoopOutcome outcome;
  RunInterruptible([&](const std::atomic<bool>* interrupt) {
    outcome = RunLoop(plant, controller ? controller->controller.get() : nullptr,
                      controller ? controller->cascade : nullptr, meas,
                      controller ? controller->cmd : own, InputsOf(cmd_in, ref_in, 0, steps, n),
                      steps, buffers[0], interrupt);
  });
  out["ticks"] = outcome.ticks;
  out["status"] = outcome.interrupted ? "interrupted" : ToString(outcome.status);
  out["message"] = outcome.message;
  return out;
}

/// A per-run list from None, one value (shared) or a list of `runs` values.
std::vector<py::object> PerRun(py::handle arg, const char* name, long* runs) {
  if (py::isinstance<py::list>(arg) || py::isinstance<py::tuple>(arg)) {
    const py::sequence seq = py::reinterpret_borrow<py::sequence>(arg);
    const long count = static_cast<long>(seq.size());
    if (*runs >= 0 && *runs != count)
      throw py::value_error(std::string(name) + ": " + std::to_string(count) +
                            " runs, other arguments have " + std::to_string(*runs));
    *runs = count;
    std::vector<py::object> out;
    for (const auto& x : seq) out.push_back(py::reinterpret_borrow<py::object>(x));
    return out;
  }
  return {py::reinterpret_borrow<py::object>(arg)};
}

struct RunSetup {
  Scenario scenario;
  std::optional<ControllerSection> controller;
  VectorX q0;
  std::string error;  ///< set when the run cannot start
  std::string status = "ok", message;
};

py::dict Rollout(const Robot& robot, long steps, py::handle plant_cfg, py::handle ctrl_cfg,
                 py::handle initial_q, py::handle commands, py::handle reference, int jobs) {
  if (steps < 0) throw py::value_error("steps must be >= 0");
  const int n = robot.model.njoints;
  long runs = -1;
  const auto plants = PerRun(plant_cfg, "plant", &runs);
  const auto ctrls = PerRun(ctrl_cfg, "controller", &runs);
  const auto cmd_in = TickArray(commands, "commands", steps, n, true, &runs);
  const auto ref_in = TickArray(reference, "reference", steps, -1, true, &runs);
  std::optional<Array> q_in;
  if (!initial_q.is_none()) {
    q_in = Array::ensure(initial_q);
    if (!q_in || q_in->shape(q_in->ndim() - 1) != n || q_in->ndim() > 2)
      throw py::value_error("initial_q: expected shape ([runs,] " + std::to_string(n) + ")");
    if (q_in->ndim() == 2) {
      if (runs >= 0 && runs != q_in->shape(0))
        throw py::value_error("initial_q: " + std::to_string(q_in->shape(0)) +
                              " runs, other arguments have " + std::to_string(runs));
      runs = q_in->shape(0);
    }
  }
  if (runs < 0) runs = 1;
  const bool open_loop = ctrls.size() == 1 && ctrls[0].is_none();
  if (open_loop && !cmd_in) throw py::value_error("rollout: give a controller or commands");
  if (!open_loop && cmd_in)
    throw py::value_error("rollout: commands are for an open loop (controller=None)");

  std::vector<RunSetup> setups(static_cast<std::size_t>(runs));
  for (long r = 0; r < runs; ++r) {  // parsing needs the GIL: before the threads
    RunSetup& s = setups[static_cast<std::size_t>(r)];
    try {
      s.scenario = ScenarioFromDict(plants[plants.size() == 1 ? 0 : r], PlantKeys());
      if (!open_loop) s.controller = ControllerFromDict(ctrls[ctrls.size() == 1 ? 0 : r], n);
      s.q0 = q_in ? VectorX(Eigen::Map<const VectorX>(
                        q_in->data() + (q_in->ndim() == 2 ? r * n : 0), n))
                  : robot.q_home;
    } catch (const std::exception& e) {
      s.error = e.what();
    }
  }
  std::vector<SignalBuffers> buffers;
  py::dict out = AllocateSignals(robot.model, runs, steps, &buffers);
  RunInterruptible([&](const std::atomic<bool>* interrupt) {
    ParallelFor(static_cast<std::size_t>(runs), jobs, [&](std::size_t r) {
      RunSetup& s = setups[r];
      try {
        if (!s.error.empty()) throw ConfigError(s.error);
        const auto plant = MakePlant(robot, s.scenario);
        plant->Reset(plant->RestState(s.q0));
        std::unique_ptr<Controller> controller;
        if (s.controller)
          controller = ControllerRegistry::Global()
                           .Get(s.controller->type)
                           .create(robot, s.controller->params());
        Measurement meas;
        meas.Resize(n);
        Command cmd;
        cmd.Resize(n);
        const LoopOutcome o = RunLoop(
            *plant, controller.get(), dynamic_cast<ControlCascade*>(controller.get()), meas, cmd,
            InputsOf(cmd_in, ref_in, static_cast<long>(r), steps, n), steps, buffers[r], interrupt);
        s.status = o.interrupted ? "interrupted" : ToString(o.status);
        s.message = o.message;
      } catch (const std::exception& e) {
        s.status = "error";
        s.message = e.what();
        FillNan(Signals(robot.model), 0, steps, buffers[r]);
      }
    });
  });
  py::list status, message;
  for (const auto& s : setups) {
    status.append(s.status);
    message.append(s.message);
  }
  out["status"] = status;
  out["message"] = message;
  return out;
}

}  // namespace

void BindRollout(py::module_& m) {
  auto plant = py::reinterpret_borrow<py::class_<Plant>>(m.attr("Plant"));
  plant.def("run", &PlantRun, py::arg("steps"), py::arg("controller") = py::none(),
            py::arg("commands") = py::none(), py::arg("reference") = py::none(),
            "Runs `steps` ticks in C++ with the GIL released (sense -> update -> log -> step) from "
            "the current state and returns the logged signals (steps, width) as a dict of arrays "
            "(docs/python.md#signals) plus ticks, status and message. controller: a Controller "
            "(its state carries on), or None with commands (steps, n) for an open loop. "
            "reference: (steps, 7 | 13 | 19) Cartesian references [p, quat xyzw, V_D, A_D] for "
            "a ControlCascade.");
  m.def("rollout", &Rollout, py::arg("robot"), py::arg("steps"), py::arg("plant") = py::none(),
        py::arg("controller") = py::none(), py::arg("initial_q") = py::none(),
        py::arg("commands") = py::none(), py::arg("reference") = py::none(), py::arg("jobs") = 0,
        "Independent runs on `jobs` threads (0: all cores), GIL released. Per run (a list, or one "
        "value for all): plant config dict, controller params dict (None: open loop with "
        "commands), initial_q (runs, n), commands (runs, steps, n), reference (runs, steps, 7 | "
        "13 | 19). Returns the signals as (runs, steps, width) arrays plus status and message "
        "lists: a failed run has its message and NaN rows, the others are complete. Results do "
        "not depend on jobs.");
}

}  // namespace orbitank::python
