// Controllers from Python: ControlCascade (Fig. 2) and any registered controller type, built from
// a dict of the keys of a scenario's `controller:` section (py_scenario_dict.hpp), with the same
// validation and messages as a scenario file; a step API (activate, update) and the cascade's
// references, mode and diagnostics.
#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"
#include "orbitank/scenario/controller_registry.hpp"
#include "py_common.hpp"
#include "py_controller.hpp"
#include "py_params.hpp"
#include "py_scenario_dict.hpp"

namespace orbitank::python {
namespace {

std::unique_ptr<PyController> MakeFromDict(const Robot& robot, py::handle params) {
  return MakePyController(robot, ControllerFromDict(params, robot.model.njoints));
}

std::unique_ptr<PyCascade> MakeCascade(const Robot& robot, py::handle params) {
  std::unique_ptr<PyController> c = MakeFromDict(robot, params);
  if (c->cascade == nullptr)
    throw ConfigError(std::string(kDictSource) + ": controller.type: ControlCascade needs type " +
                      "cascade, got '" + c->type + "' (make_controller builds any type)");
  return std::unique_ptr<PyCascade>(static_cast<PyCascade*>(c.release()));
}

/// A reference from a 4x4 pose, or a row [p (3), quat xyzw (4), V_D (6), A_D (6)] of 7, 13 or
/// 19 numbers (Trajectory.evaluate); the quaternion as the runner converts it.
CartesianReference ReferenceOf(const MatrixXR& pose) {
  CartesianReference ref;
  if (pose.rows() == 4 && pose.cols() == 4) {
    ref.X_WD = ToIsometry(pose, "X_WD");
    return ref;
  }
  const Eigen::Index k = pose.size();
  if (std::min(pose.rows(), pose.cols()) != 1 || (k != 7 && k != 13 && k != 19))
    throw py::value_error("X_WD: expected a 4x4 pose or 7, 13 or 19 numbers");
  const Eigen::Map<const VectorX> r(pose.data(), k);
  const Quaternion q(r[6], r[3], r[4], r[5]);
  if (!(std::abs(q.norm() - 1.0) < 1e-9)) throw py::value_error("X_WD: quaternion not unit");
  ref.X_WD.linear() = q.toRotationMatrix();
  ref.X_WD.translation() = r.head<3>();
  if (k >= 13) ref.V_D = r.segment<6>(7);
  if (k >= 19) ref.A_D = r.segment<6>(13);
  return ref;
}

}  // namespace

std::unique_ptr<PyController> MakePyController(const Robot& robot,
                                               const ControllerSection& section) {
  return WrapController(
      ControllerRegistry::Global().Get(section.type).create(robot, section.params()), section,
      robot);
}

std::unique_ptr<PyController> WrapController(std::unique_ptr<Controller> controller,
                                             const ControllerSection& section, const Robot& robot) {
  auto* cascade = dynamic_cast<ControlCascade*>(controller.get());
  std::unique_ptr<PyController> out =
      cascade != nullptr ? std::make_unique<PyCascade>() : std::make_unique<PyController>();
  out->controller = std::move(controller);
  out->cascade = cascade;
  out->type = section.type;
  out->rate_hz = section.rate_hz;
  out->cmd.Resize(robot.model.njoints);
  return out;
}

namespace {

ControlCascade& CascadeOf(PyController& c) {
  if (c.cascade == nullptr) throw py::type_error("not a cascade controller (" + c.type + ")");
  return *c.cascade;
}

void BindDiagnostics(py::module_& m) {
  py::class_<CascadeDiagnostics>(m, "CascadeDiagnostics",
                                 "What the cascade computed in its last update (read-only views).")
      .def_readonly("t", &CascadeDiagnostics::t)
      .def_property_readonly("mode", [](const CascadeDiagnostics& d) { return EnumName(d.mode); })
      .def_readonly("status", &CascadeDiagnostics::status)
      .def_readonly("model_updated", &CascadeDiagnostics::model_updated)
      .def_property_readonly(
          "X_WT", [](const CascadeDiagnostics& d) { return ToMatrix4(d.X_WT); },
          "estimated TCP pose (4x4)")
      .def_property_readonly(
          "X_WD", [](const CascadeDiagnostics& d) { return ToMatrix4(d.X_WD); },
          "desired TCP pose (4x4)")
      .def_readonly("e_x", &CascadeDiagnostics::e_x, "[p - p_d; 2 eps] (6)")
      .def_readonly("e_dot", &CascadeDiagnostics::e_dot)
      .def_readonly("position_error", &CascadeDiagnostics::position_error)
      .def_readonly("orientation_error", &CascadeDiagnostics::orientation_error)
      .def_readonly("q_hat", &CascadeDiagnostics::q_hat)
      .def_readonly("dq_hat", &CascadeDiagnostics::dq_hat)
      .def_readonly("q_ref", &CascadeDiagnostics::q_ref)
      .def_readonly("tau_d", &CascadeDiagnostics::tau_d)
      .def_readonly("u", &CascadeDiagnostics::u)
      .def_readonly("tau_f_hat", &CascadeDiagnostics::tau_f_hat)
      .def_readonly("F_c", &CascadeDiagnostics::F_c)
      .def_readonly("K_c", &CascadeDiagnostics::K_c)
      .def_readonly("D_c", &CascadeDiagnostics::D_c)
      .def_readonly("K_c_const", &CascadeDiagnostics::K_c_const)
      .def_readonly("lambda_inv_min", &CascadeDiagnostics::lambda_inv_min)
      .def_readonly("tank_energy", &CascadeDiagnostics::tank_energy)
      .def_readonly("tank_inflow", &CascadeDiagnostics::tank_inflow)
      .def_readonly("tank_outflow", &CascadeDiagnostics::tank_outflow)
      .def_readonly("tank_deficit", &CascadeDiagnostics::tank_deficit)
      .def_readonly("gamma", &CascadeDiagnostics::gamma)
      .def_readonly("sigma", &CascadeDiagnostics::sigma)
      .def_readonly("V1", &CascadeDiagnostics::V1)
      .def_readonly("power_applied", &CascadeDiagnostics::power_applied)
      .def("__repr__", [](const CascadeDiagnostics& d) {
        return "<orbitank.CascadeDiagnostics t=" + std::to_string(d.t) + " mode='" +
               EnumName(d.mode) + "' position_error=" + std::to_string(d.position_error) +
               " tank_energy=" + std::to_string(d.tank_energy) + ">";
      });
}

void BindControllerClass(py::module_& m) {
  py::class_<PyController>(m, "Controller",
                           "A controller of the registry (controller.type) with its rate. "
                           "update() returns the command u as a view of its own buffer: the next "
                           "update overwrites it (copy() to keep).")
      .def_readonly("type", &PyController::type)
      .def_readonly("rate_hz", &PyController::rate_hz)
      .def_property_readonly("dt", [](const PyController& c) { return 1.0 / c.rate_hz; })
      .def_readonly("status", &PyController::status, "ControlStatus bits of the last update")
      .def(
          "activate",
          [](PyController& c, const Measurement& meas) { c.controller->Activate(meas); },
          py::arg("measurement"), "Resets the internal states to the measured state.")
      .def(
          "update",
          [](PyController& c, const Measurement& meas, std::optional<double> dt) -> VectorX& {
            CheckSize("measurement.theta", meas.theta.size(), c.cmd.u.size());
            c.status = c.controller->Update(meas, dt.value_or(1.0 / c.rate_hz), &c.cmd);
            return c.cmd.u;
          },
          py::arg("measurement"), py::arg("dt") = py::none(),
          py::return_value_policy::reference_internal,
          "One control tick (dt: 1 / rate_hz): the motor torques u (n), a view (see the class).")
      .def_property_readonly(
          "command", [](PyController& c) -> Command& { return c.cmd; },
          py::return_value_policy::reference_internal, "the Command the updates write")
      .def("__repr__", [](const PyController& c) {
        return "<orbitank.Controller type='" + c.type + "' rate_hz=" + std::to_string(c.rate_hz) +
               ">";
      });
  m.def("make_controller", &MakeFromDict, py::arg("robot"), py::arg("params") = py::none(),
        "The controller of params['type'] (default 'cascade') for this robot; params are the keys "
        "of a scenario's controller: section.");
}

void BindCascadeClass(py::module_& m) {
  py::class_<PyCascade, PyController>(
      m, "ControlCascade",
      "The control structure of Fig. 2 (control/control_cascade.hpp). params: the keys of a "
      "scenario's controller: section (mode, model_divider, law, gains, tank, ...; "
      "docs/scenarios.md), checked as in a scenario file.")
      .def(py::init(&MakeCascade), py::arg("robot"), py::arg("params") = py::none())
      .def_property_readonly("mode", [](PyController& c) { return EnumName(CascadeOf(c).mode()); })
      .def(
          "set_mode",
          [](PyController& c, const std::string& mode) {
            CascadeOf(c).SetMode(ParseEnum<ControlMode>(mode, "mode"));
          },
          py::arg("mode"), "'impedance' or 'position', blended without a torque jump.")
      .def(
          "set_cartesian_reference",
          [](PyController& c, const MatrixXR& X_WD, std::optional<VectorX> V_D,
             std::optional<VectorX> A_D) {
            CartesianReference ref = ReferenceOf(X_WD);
            if (V_D) CheckSize("V_D", V_D->size(), 6), ref.V_D = *V_D;
            if (A_D) CheckSize("A_D", A_D->size(), 6), ref.A_D = *A_D;
            CascadeOf(c).SetCartesianReference(ref);
          },
          py::arg("X_WD"), py::arg("V_D") = py::none(), py::arg("A_D") = py::none(),
          "Desired TCP pose (4x4, or a row [p, quat xyzw(, V_D(, A_D))] of 7, 13 or 19 numbers "
          "as Trajectory.evaluate gives), twist and acceleration ([linear; angular], world).")
      .def(
          "set_joint_reference",
          [](PyController& c, ConstRefVectorX q, std::optional<VectorX> dq,
             std::optional<VectorX> tau_ff) {
            CascadeOf(c).SetJointReference(q, dq.value_or(VectorX()), tau_ff.value_or(VectorX()));
          },
          py::arg("q"), py::arg("dq") = py::none(), py::arg("tau_ff") = py::none(),
          "Joint reference of position mode (n each).")
      .def(
          "set_nullspace_posture",
          [](PyController& c, ConstRefVectorX q_n) {
            CheckSize("q_n", q_n.size(), c.cmd.u.size());
            CascadeOf(c).SetNullspacePosture(q_n);
          },
          py::arg("q_n"))
      .def_property_readonly(
          "diagnostics",
          [](PyController& c) -> const CascadeDiagnostics& { return CascadeOf(c).diagnostics(); },
          py::return_value_policy::reference_internal)
      .def("__repr__", [](PyController& c) {
        return "<orbitank.ControlCascade mode='" + std::string(EnumName(CascadeOf(c).mode())) +
               "' rate_hz=" + std::to_string(c.rate_hz) + ">";
      });
}

}  // namespace

void BindControl(py::module_& m) {
  BindDiagnostics(m);
  BindControllerClass(m);
  BindCascadeClass(m);
}

}  // namespace orbitank::python
