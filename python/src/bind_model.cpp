// Model (immutable kinematic tree), Data (results of the algorithms) and Robot (Model + drives,
// TCP, sensors), with their loaders. Vectors of the Model and the Data's results are read-only
// numpy views into the C++ object (kept alive by the view); poses are 4x4 copies.
#include <pybind11/stl.h>

#include <sstream>

#include "orbitank/model/data.hpp"
#include "orbitank/model/model.hpp"
#include "orbitank/robot/robot.hpp"
#include "orbitank/robot/robot_loader.hpp"
#include "orbitank/robot/urdf_model.hpp"
#include "py_common.hpp"

namespace orbitank::python {
namespace {

/// (count, 4, 4) array of poses.
py::array_t<double> PoseStack(const std::vector<Isometry3>& poses) {
  py::array_t<double> out({static_cast<py::ssize_t>(poses.size()), py::ssize_t{4}, py::ssize_t{4}});
  auto a = out.mutable_unchecked<3>();
  for (std::size_t k = 0; k < poses.size(); ++k) {
    const Eigen::Matrix4d T = poses[k].matrix();
    for (int i = 0; i < 4; ++i)
      for (int j = 0; j < 4; ++j) a(static_cast<py::ssize_t>(k), i, j) = T(i, j);
  }
  return out;
}

std::string ModelRepr(const Model& m) {
  std::ostringstream os;
  os << "<orbitank.Model '" << m.name << "' " << EnumName(m.base_type) << " base, nq=" << m.nq
     << " nv=" << m.nv << " njoints=" << m.njoints << " nbodies=" << m.nbodies
     << " frames=" << m.frames.size() << ">";
  return os.str();
}

void BindModelClass(py::module_& m) {
  py::class_<Model>(m, "Model",
                    "The rigid multibody model (immutable tree). Floating base: q = [p_WB (3), "
                    "quaternion x y z w (4), joints (n)], v = [v_B, omega_B in base axes (6), "
                    "joint rates (n)]; fixed base: q = joints. Spatial vectors [linear; angular].")
      .def_readonly("name", &Model::name)
      .def_property_readonly(
          "base", [](const Model& x) { return EnumName(x.base_type); }, "'floating' or 'fixed'")
      .def_property_readonly("floating", &Model::floating)
      .def_readonly("nq", &Model::nq)
      .def_readonly("nv", &Model::nv)
      .def_readonly("njoints", &Model::njoints)
      .def_readonly("nbodies", &Model::nbodies)
      .def_readonly("body_names", &Model::body_names)
      .def_readonly("parent", &Model::parent)
      .def_readonly("joint_names", &Model::joint_names)
      .def_readonly("q_lower", &Model::q_lower, "joint position limits (n), view")
      .def_readonly("q_upper", &Model::q_upper, "joint position limits (n), view")
      .def_readonly("velocity_limit", &Model::velocity_limit)
      .def_readonly("effort_limit", &Model::effort_limit)
      .def_property(
          "gravity", [](const Model& x) { return x.gravity; },
          [](Model& x, ConstRefVectorX g) {  // VectorX: pybind11's fixed-size caster warns
            CheckSize("gravity", g.size(), 3);
            x.gravity = g;
          },
          "gravity in world axes [m/s^2] (3); read by every algorithm call")
      .def_property_readonly("frame_names",
                             [](const Model& x) {
                               std::vector<std::string> names;
                               for (const auto& f : x.frames) names.push_back(f.name);
                               return names;
                             })
      .def_property_readonly(
          "tcp_frame", [](const Model& x) { return x.tcp_frame; },
          "index of the TCP frame (-1 if none)")
      .def_property_readonly("joint_q_offset", &Model::joint_q_offset)
      .def_property_readonly("joint_v_offset", &Model::joint_v_offset)
      .def("frame_index", &Model::FrameIndex, py::arg("name"), "index of a frame, -1 if none")
      .def("neutral", &Model::Neutral, "the neutral configuration (nq): identity base, joints 0")
      .def("__repr__", &ModelRepr);
}

void BindDataClass(py::module_& m) {
  using RO = py::return_value_policy;
  py::class_<Data>(m, "Data",
                   "Results and scratch of the algorithms for one Model, sized once. The array "
                   "attributes are read-only views of the C++ buffers: the next call overwrites "
                   "them (copy() to keep a value).")
      .def(py::init<const Model&>(), py::arg("model"))
      .def_property_readonly(
          "M", [](const Data& d) -> const MatrixX& { return d.M; }, RO::reference_internal,
          "mass matrix M_s (nv x nv), eq. (4)")
      .def_property_readonly(
          "nle", [](const Data& d) -> const VectorX& { return d.nle; }, RO::reference_internal,
          "C v + g (nv)")
      .def_property_readonly(
          "tau", [](const Data& d) -> const VectorX& { return d.tau; }, RO::reference_internal,
          "result of rnea (nv)")
      .def_property_readonly(
          "ddq", [](const Data& d) -> const VectorX& { return d.ddq; }, RO::reference_internal,
          "result of forward_dynamics (nv)")
      .def_property_readonly(
          "h_W", [](const Data& d) -> const Vector6& { return d.h_W; }, RO::reference_internal,
          "[linear; angular momentum about W], world")
      .def_property_readonly(
          "com_W", [](const Data& d) -> const Vector3& { return d.com_W; }, RO::reference_internal)
      .def_readonly("mass_total", &Data::mass_total)
      .def_readonly("kinetic_energy", &Data::kinetic_energy)
      .def_property_readonly(
          "M_sigma", [](const Data& d) -> const MatrixX& { return d.M_sigma; },
          RO::reference_internal, "reduced joint inertia (n x n), eq. (22)")
      .def_property_readonly(
          "J_gen", [](const Data& d) -> const Matrix6X& { return d.J_gen; }, RO::reference_internal,
          "generalized Jacobian (6 x n)")
      .def_property_readonly(
          "Lambda_sigma", [](const Data& d) -> const Matrix6& { return d.Lambda_sigma; },
          RO::reference_internal, "task inertia (6 x 6), eq. (24)")
      .def_property_readonly(
          "X_WB", [](const Data& d) { return PoseStack(d.X_WB); },
          "body poses (nbodies, 4, 4), copy")
      .def_property_readonly(
          "X_WF", [](const Data& d) { return PoseStack(d.X_WF); },
          "frame poses (nframes, 4, 4), copy")
      .def_property_readonly(
          "V_B",
          [](const Data& d) {
            MatrixXR V(static_cast<Eigen::Index>(d.V_B.size()), 6);
            for (std::size_t i = 0; i < d.V_B.size(); ++i)
              V.row(static_cast<Eigen::Index>(i)) = d.V_B[i].transpose();
            return V;
          },
          "body twists [v_i; omega_i] in body axes (nbodies, 6), copy")
      .def("__repr__", [](const Data& d) {
        return "<orbitank.Data nv=" + std::to_string(d.M.rows()) +
               " nbodies=" + std::to_string(d.X_WB.size()) + ">";
      });
}

void BindRobotClass(py::module_& m) {
  py::class_<Robot>(m, "Robot",
                    "A robot: the rigid-body Model plus the elastic drives, software limits, TCP "
                    "and sensor frames (robot files: docs/robot_files.md).")
      .def_readonly("name", &Robot::name)
      .def_readonly("source", &Robot::source)
      .def_property_readonly(
          "model", [](const Robot& r) -> const Model& { return r.model; },
          py::return_value_policy::reference_internal)
      .def_property_readonly("njoints", [](const Robot& r) { return r.model.njoints; })
      .def_readonly("q_home", &Robot::q_home, "home joint configuration (n)")
      .def_readonly("ft_sensor_frame", &Robot::ft_sensor_frame)
      .def("stiffness", &Robot::Stiffness, "joint stiffness K (n) [Nm/rad]")
      .def("motor_inertia", &Robot::MotorInertia, "motor inertia B (n) [kg m^2], link side")
      .def("joint_damping", &Robot::JointDamping)
      .def("gear_ratio", &Robot::GearRatio)
      .def("max_motor_torque", &Robot::MaxMotorTorque)
      .def("soft_velocity_limit", &Robot::SoftVelocityLimit)
      .def("home_configuration", &Robot::HomeConfiguration,
           "full configuration (nq) at q_home, base at the origin")
      .def("__repr__", [](const Robot& r) {
        const Model& x = r.model;
        const std::string tcp =
            x.tcp_frame >= 0 ? x.frames[static_cast<std::size_t>(x.tcp_frame)].name : "none";
        return "<orbitank.Robot '" + r.name + "' " + EnumName(x.base_type) + " base, " +
               std::to_string(x.njoints) + " joints, tcp '" + tcp + "'>";
      });
}

}  // namespace

void BindModel(py::module_& m) {
  BindModelClass(m);
  BindDataClass(m);
  BindRobotClass(m);
  m.def(
      "builtin_robot",
      [](const std::string& base) { return LoadBuiltinRobot(ParseEnum<BaseType>(base, "base")); },
      py::arg("base") = "floating",
      "The built-in CAESAR-like robot: 'floating' (800 kg servicer in orbit, no gravity) or "
      "'fixed' (ground test, gravity -9.81 z).");
  m.def("load_robot", &LoadRobot, py::arg("urdf_path"), py::arg("yaml_path"),
        "A robot from a URDF file and its YAML sidecar; ConfigError on any problem.");
  m.def(
      "load_robot_from_strings",
      [](const std::string& urdf, const std::string& yaml, const std::string& urdf_name,
         const std::string& yaml_name) {
        return LoadRobotFromStrings(urdf, yaml, urdf_name, yaml_name);
      },
      py::arg("urdf"), py::arg("yaml"), py::arg("urdf_name") = "<urdf string>",
      py::arg("yaml_name") = "<yaml string>");
  m.def(
      "to_fixed_base",
      [](const Robot& robot, ConstRefVectorX gravity) {
        CheckSize("gravity", gravity.size(), 3);
        return ToFixedBase(robot, Vector3(gravity));
      },
      py::arg("robot"), py::arg("gravity"),
      "The fixed-base variant of a robot (base at the world origin, this gravity).");
  m.def(
      "load_urdf_model",
      [](const std::string& path, const std::string& base) {
        return LoadUrdfModel(path, ParseEnum<BaseType>(base, "base"));
      },
      py::arg("urdf_path"), py::arg("base") = "fixed",
      "The rigid-body Model of a URDF alone (no drives): enough for the dynamics algorithms.");
  m.def(
      "load_urdf_model_from_string",
      [](const std::string& urdf, const std::string& base, const std::string& name) {
        return LoadUrdfModelFromString(urdf, ParseEnum<BaseType>(base, "base"), name);
      },
      py::arg("urdf"), py::arg("base") = "fixed", py::arg("name") = "<urdf string>");
}

}  // namespace orbitank::python
