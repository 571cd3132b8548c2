// The plant simulator from Python (plant/plant.hpp), configured by a dict of scenario keys (plant:
// the plant's options with walls, target, wrenches, sensors, perturbation; seed;
// controller.rate_hz), built as the runner builds it (BuildPlant, scenario/runner.hpp). Step API:
// sense(m) -> Measurement, step(u) -> status; the batch API (run) is in bind_rollout.cpp.
#include "orbitank/plant/plant.hpp"
#include "orbitank/scenario/runner.hpp"
#include "orbitank/scenario/scenario_yaml.hpp"
#include "py_common.hpp"
#include "py_plant.hpp"
#include "py_scenario_dict.hpp"

namespace orbitank::python {

std::unique_ptr<Plant> MakePlant(const Robot& robot, const Scenario& s) {
  return BuildPlant(s, robot);  // as the runner builds it
}

const std::set<std::string>& PlantKeys() {
  static const std::set<std::string> keys = {"plant", "seed", "controller"};
  return keys;
}

namespace {

void BindState(py::module_& m) {
  py::class_<PlantState> cls(m, "PlantState",
                             "Everything Plant.reset needs to restart a run exactly (vectors are "
                             "writable views; Plant.reset checks their sizes).");
  VectorProperty(cls, "q", &PlantState::q, "link configuration (nq)", false);
  VectorProperty(cls, "v", &PlantState::v, "link velocity (nv)", false);
  VectorProperty(cls, "theta", &PlantState::theta, "motor positions (n)", false);
  VectorProperty(cls, "dtheta", &PlantState::dtheta, "motor rates (n)", false);
  VectorProperty(cls, "friction_z", &PlantState::friction_z, "LuGre bristles (n)", false);
  VectorProperty(cls, "slip", &PlantState::slip, "stick/slip mode (n)", false);
  VectorProperty(cls, "u", &PlantState::u, "motor torque of the last period (n)", false);
  cls.def(py::init<>())
      .def_readwrite("t", &PlantState::t)
      .def("copy", [](const PlantState& s) { return PlantState(s); })
      .def("__repr__", [](const PlantState& s) {
        return "<orbitank.PlantState t=" + std::to_string(s.t) +
               " nq=" + std::to_string(s.q.size()) + ">";
      });
}

py::dict EnergyDict(const EnergyLedger& e) {
  py::dict d;
  d["kinetic_links"] = e.kinetic_links;
  d["kinetic_motors"] = e.kinetic_motors;
  d["spring_potential"] = e.spring_potential;
  d["gravity_potential"] = e.gravity_potential;
  d["total"] = e.Total();
  d["actuator_work"] = e.actuator_work;
  d["external_work"] = e.external_work;
  d["friction_dissipation"] = e.friction_dissipation;
  d["damping_dissipation"] = e.damping_dissipation;
  d["residual"] = e.Residual();
  return d;
}

void BindPlantClass(py::module_& m) {
  using RO = py::return_value_policy;
  py::class_<Plant>(m, "Plant",
                    "The ground-truth simulator (eqs. (1)-(4)): robot, friction, contacts, "
                    "sensors. config: a dict of scenario keys (plant: {walls, target, wrenches, "
                    "sensors, perturbation, ...}, seed, controller: {rate_hz}); starts at rest at "
                    "q_home.")
      .def(py::init([](const Robot& robot, py::handle config) {
             return MakePlant(robot, ScenarioFromDict(config, PlantKeys()));
           }),
           py::arg("robot"), py::arg("config") = py::none())
      .def(
          "rest_state",
          [](const Plant& p, std::optional<VectorX> q) {
            const VectorX qj = q.value_or(p.robot().q_home);
            CheckSize("q_joints", qj.size(), p.model().njoints);
            return p.RestState(qj);
          },
          py::arg("q_joints") = py::none(), "A state at rest at these joint angles (n).")
      .def("reset", &Plant::Reset, py::arg("state"))
      .def(
          "sense",
          [](Plant& p, std::optional<Measurement*> meas) -> py::object {
            if (meas) {
              p.Sense(*meas);
              return py::cast(*meas, RO::reference);
            }
            Measurement fresh;
            p.Sense(&fresh);
            return py::cast(std::move(fresh));
          },
          py::arg("measurement") = py::none(),
          "The sensor readings now: fills `measurement` in place (no allocation) or a new one.")
      .def(
          "step",
          [](Plant& p, ConstRefVectorX u) {
            static thread_local Command cmd;
            cmd.u = u;
            return std::string(ToString(p.Step(cmd)));
          },
          py::arg("u"),
          "Advances one control period with motor torques u (n); returns the status ('ok', "
          "'bad command', ...; last_error explains).")
      .def_property_readonly("state", &Plant::state, RO::copy, "the state (a copy)")
      .def_property_readonly("time", &Plant::time)
      .def_property_readonly("control_dt", &Plant::control_dt)
      .def_property_readonly("substeps", &Plant::substeps)
      .def_property_readonly("status", [](const Plant& p) { return ToString(p.status()); })
      .def_property_readonly("last_error",
                             [](const Plant& p) { return std::string(p.last_error()); })
      .def_property_readonly("data", &Plant::data, RO::reference_internal,
                             "ground-truth kinematics at the current state (read-only)")
      .def_property_readonly("robot", &Plant::robot, RO::reference_internal,
                             "the plant's robot (perturbation applied)")
      .def_property_readonly("model", &Plant::model, RO::reference_internal)
      .def("tcp_pose",
           [](const Plant& p) {
             return ToMatrix4(p.data().X_WF[static_cast<std::size_t>(p.model().tcp_frame)]);
           })
      .def("external_wrench_on_tcp", &Plant::ExternalWrenchOnTcp)
      .def_property_readonly("joint_torque", &Plant::joint_torque, RO::copy, "tau of eq. (3)")
      .def_property_readonly("friction_torque", &Plant::friction_torque, RO::copy)
      .def_property_readonly("applied_torque", &Plant::applied_torque, RO::copy)
      .def("total_momentum", &Plant::TotalMomentum)
      .def_property_readonly("energy", [](const Plant& p) { return EnergyDict(p.energy()); })
      .def("__repr__", [](const Plant& p) {
        return "<orbitank.Plant '" + p.robot().name + "' t=" + std::to_string(p.time()) +
               " rate_hz=" + std::to_string(1.0 / p.control_dt()) +
               " substeps=" + std::to_string(p.substeps()) + " status='" + ToString(p.status()) +
               "'>";
      });
}

}  // namespace

void BindPlant(py::module_& m) {
  BindState(m);
  BindPlantClass(m);
}

}  // namespace orbitank::python
