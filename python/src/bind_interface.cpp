// Measurement and Command, the plant/controller boundary (interface/measurement.hpp). Their
// vectors are writable numpy views of the C++ members (assigning a new array copies into them and
// must keep the size), so a loop that reuses one Measurement and one Command allocates nothing.
#include "orbitank/interface/measurement.hpp"
#include "py_common.hpp"

namespace orbitank::python {

void BindInterface(py::module_& m) {
  py::class_<Measurement> meas(m, "Measurement",
                               "What a controller sees at one tick (sensors, no ground truth). "
                               "Vectors are writable views of the C++ members.");
  meas.def(py::init([](int n) {
             Measurement x;
             x.Resize(n);
             return x;
           }),
           py::arg("njoints"))
      .def_readwrite("t", &Measurement::t)
      .def_property(
          "X_WB", [](const Measurement& x) { return ToMatrix4(x.X_WB); },
          [](Measurement& x, const MatrixXR& T) { x.X_WB = ToIsometry(T, "X_WB"); },
          "base pose from navigation, 4x4 (copy)")
      .def_property(
          "V_B", [](Measurement& x) -> Vector6& { return x.V_B; },
          [](Measurement& x, ConstRefVectorX v) {
            CheckSize("V_B", v.size(), 6);
            x.V_B = v;
          },
          py::return_value_policy::reference_internal, "base twist [v_B; omega_B], base axes")
      .def_readwrite("has_wrench", &Measurement::has_wrench)
      .def_property(
          "F_sensor", [](Measurement& x) -> Vector6& { return x.F_sensor; },
          [](Measurement& x, ConstRefVectorX v) {
            CheckSize("F_sensor", v.size(), 6);
            x.F_sensor = v;
          },
          py::return_value_policy::reference_internal, "wrist wrench in the sensor frame")
      .def("copy", [](const Measurement& x) { return Measurement(x); })
      .def("__repr__", [](const Measurement& x) {
        return "<orbitank.Measurement t=" + std::to_string(x.t) +
               " njoints=" + std::to_string(x.theta.size()) + ">";
      });
  VectorProperty(meas, "theta", &Measurement::theta, "motor positions, link side [rad]");
  VectorProperty(meas, "dtheta", &Measurement::dtheta, "motor rates [rad/s]");
  VectorProperty(meas, "tau", &Measurement::tau, "link-side joint torques [Nm]");
  VectorProperty(meas, "dtau", &Measurement::dtau, "torque rates [Nm/s]");

  py::class_<Command> cmd(m, "Command", "Motor torques u of eq. (1), link side [Nm].");
  cmd.def(py::init([](int n) {
            Command x;
            x.Resize(n);
            return x;
          }),
          py::arg("njoints"))
      .def("__repr__", [](const Command& x) {
        return "<orbitank.Command njoints=" + std::to_string(x.u.size()) + ">";
      });
  VectorProperty(cmd, "u", &Command::u, "motor torques [Nm] (view)");
}

}  // namespace orbitank::python
