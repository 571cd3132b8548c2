// The rigid-body algorithms of dynamics/algorithms.hpp with numpy in and out. Each function
// checks the sizes the C++ API only asserts (ValueError) and returns a copy of its result (the
// same values stay readable as views on Data). Frames by name or index; Jacobian rows
// [linear; angular], in world axes ("world") or the frame's own axes ("local").
#include <algorithm>
#include <variant>

#include "orbitank/dynamics/algorithms.hpp"
#include "py_common.hpp"

namespace orbitank::python {
namespace {

using FrameArg = std::variant<int, std::string>;

/// Vector arguments as float64 C arrays (numpy converts other inputs, copying them) and results
/// as new arrays filled by one copy: pybind11's Eigen casters cost about 0.2 us more per argument
/// and result (docs/benchmarks.md, "Python").
using In = py::array_t<double, py::array::c_style | py::array::forcecast>;

Eigen::Map<const VectorX> Vec(const In& a, const char* name, Eigen::Index n) {
  if (a.ndim() != 1) throw py::value_error(std::string(name) + ": expected a 1-D array");
  CheckSize(name, a.shape(0), n);
  return Eigen::Map<const VectorX>(a.data(), n);
}

py::array_t<double> Out(const VectorX& x) {
  py::array_t<double> a(x.size());
  std::copy(x.data(), x.data() + x.size(), a.mutable_data());
  return a;
}

/// A C-ordered copy of a (column-major) Eigen matrix.
template <class M>
py::array_t<double> OutMatrix(const M& x) {
  py::array_t<double> a({x.rows(), x.cols()});
  Eigen::Map<MatrixXR>(a.mutable_data(), x.rows(), x.cols()) = x;
  return a;
}

int FrameOf(const Model& model, const FrameArg& frame) {
  int index = -1;
  if (const auto* name = std::get_if<std::string>(&frame)) {
    index = model.FrameIndex(*name);
    if (index < 0) {
      std::string known;
      for (const auto& f : model.frames) known += (known.empty() ? "" : ", ") + f.name;
      throw py::value_error("unknown frame '" + *name + "' (known: " + known + ")");
    }
  } else {
    index = std::get<int>(frame);
    if (index < 0 || index >= static_cast<int>(model.frames.size()))
      throw py::value_error("frame index " + std::to_string(index) + " out of range [0, " +
                            std::to_string(model.frames.size()) + ")");
  }
  return index;
}

ReferenceFrame ReferenceOf(const std::string& name) {
  if (name == "world") return ReferenceFrame::kWorld;
  if (name == "local") return ReferenceFrame::kLocal;
  throw py::value_error("reference: expected 'world' or 'local', got '" + name + "'");
}

void CheckData(const Model& model, const Data& data) {
  if (data.M.rows() != model.nv || static_cast<int>(data.X_WB.size()) != model.nbodies ||
      data.X_WF.size() != model.frames.size())
    throw py::value_error("data was not made for this model (Data(model))");
}

void BindKinematics(py::module_& m) {
  m.def(
      "forward_kinematics",
      [](const Model& model, Data& data, const In& q, std::optional<In> v) {
        CheckData(model, data);
        if (v) {
          ForwardKinematics(model, data, Vec(q, "q", model.nq), Vec(*v, "v", model.nv));
        } else {
          ForwardKinematics(model, data, Vec(q, "q", model.nq));
        }
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v") = py::none(),
      "Body and frame poses at q (data.X_WB, data.X_WF); with v also body twists (data.V_B).");
  m.def(
      "frame_pose",
      [](const Model& model, const Data& data, const FrameArg& frame) {
        CheckData(model, data);
        return ToMatrix4(data.X_WF[static_cast<std::size_t>(FrameOf(model, frame))]);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      "4x4 pose X_WF of a frame at the last forward_kinematics.");
  m.def(
      "body_pose",
      [](const Model& model, const Data& data, int body) {
        CheckData(model, data);
        if (body < 0 || body >= model.nbodies) throw py::value_error("body index out of range");
        return ToMatrix4(data.X_WB[static_cast<std::size_t>(body)]);
      },
      py::arg("model"), py::arg("data"), py::arg("body"),
      "4x4 pose X_WB of a body at the last forward_kinematics.");
  m.def(
      "frame_jacobian",
      [](const Model& model, const Data& data, const FrameArg& frame, const std::string& ref) {
        CheckData(model, data);
        py::array_t<double> out({py::ssize_t{6}, py::ssize_t{model.nv}});
        Eigen::Map<Eigen::Matrix<double, 6, Eigen::Dynamic, Eigen::RowMajor>> J(out.mutable_data(),
                                                                                6, model.nv);
        // The C++ API fills a column-major 6 x nv; its scratch is reused, then copied once.
        Matrix6X& scratch = const_cast<Data&>(data).J_scratch;
        FrameJacobian(model, data, FrameOf(model, frame), ReferenceOf(ref), scratch);
        J = scratch;
        return out;
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = "world",
      "6 x nv Jacobian of a frame (rows [linear; angular]) at the last forward_kinematics.");
  m.def(
      "frame_jdot_v",
      [](const Model& model, Data& data, const FrameArg& frame, const std::string& ref) {
        CheckData(model, data);
        const Vector6 a = FrameJdotV(model, data, FrameOf(model, frame), ReferenceOf(ref));
        return Out(a);
      },
      py::arg("model"), py::arg("data"), py::arg("frame"), py::arg("reference") = "world",
      "Jdot v of a frame (6): its classical acceleration for zero ddq, at the state of the last "
      "forward_kinematics(q, v).");
}

void BindInertiaAlgorithms(py::module_& m) {
  m.def(
      "crba",
      [](const Model& model, Data& data, const In& q) {
        CheckData(model, data);
        return OutMatrix(Crba(model, data, Vec(q, "q", model.nq)));
      },
      py::arg("model"), py::arg("data"), py::arg("q"),
      "Mass matrix M_s (nv x nv), eq. (4), composite-rigid-body algorithm (also data.M).");
  m.def(
      "nonlinear_effects",
      [](const Model& model, Data& data, const In& q, const In& v) {
        CheckData(model, data);
        return Out(NonLinearEffects(model, data, Vec(q, "q", model.nq), Vec(v, "v", model.nv)));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), "Bias C(q, v) v + g(q) (nv).");
  m.def(
      "rnea",
      [](const Model& model, Data& data, const In& q, const In& v, const In& a) {
        CheckData(model, data);
        return Out(
            Rnea(model, data, Vec(q, "q", model.nq), Vec(v, "v", model.nv), Vec(a, "a", model.nv)));
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"), py::arg("a"),
      "Inverse dynamics M a + C v + g (nv), recursive Newton-Euler.");
  const auto fd = [](auto algorithm) {
    return [algorithm](const Model& model, Data& data, const In& q, const In& v, const In& tau) {
      CheckData(model, data);
      return Out(algorithm(model, data, Vec(q, "q", model.nq), Vec(v, "v", model.nv),
                           Vec(tau, "tau", model.nv)));
    };
  };
  m.def("forward_dynamics", fd(&ForwardDynamics), py::arg("model"), py::arg("data"), py::arg("q"),
        py::arg("v"), py::arg("tau"),
        "Acceleration ddq (nv) for generalized force tau (articulated-body algorithm).");
  m.def("forward_dynamics_crba", fd(&ForwardDynamicsCrba), py::arg("model"), py::arg("data"),
        py::arg("q"), py::arg("v"), py::arg("tau"),
        "The same by CRBA + RNEA + sparse L^T D L (also leaves data.M and data.nle).");
}

void BindMomentumAndReduced(py::module_& m) {
  m.def(
      "compute_momentum_and_energy",
      [](const Model& model, Data& data, const In& q, const In& v) {
        CheckData(model, data);
        ComputeMomentumAndEnergy(model, data, Vec(q, "q", model.nq), Vec(v, "v", model.nv));
        py::dict out;
        out["h_W"] = data.h_W;
        out["com_W"] = data.com_W;
        out["mass_total"] = data.mass_total;
        out["kinetic_energy"] = data.kinetic_energy;
        return out;
      },
      py::arg("model"), py::arg("data"), py::arg("q"), py::arg("v"),
      "Total momentum h_W (6, [linear; angular about W], world), centre of mass com_W (3), "
      "mass_total and kinetic_energy, as a dict (also on data).");
  m.def(
      "compute_reduced_dynamics",
      [](const Model& model, Data& data, const FrameArg& frame,
         std::optional<VectorX> extra_joint_inertia, bool compute_lambda) {
        CheckData(model, data);
        const VectorX extra = extra_joint_inertia.value_or(VectorX());
        if (extra.size() != 0) CheckSize("extra_joint_inertia", extra.size(), model.njoints);
        ComputeReducedDynamics(model, data, FrameOf(model, frame), extra, compute_lambda);
        return py::make_tuple(OutMatrix(data.M_sigma), OutMatrix(data.J_gen),
                              OutMatrix(data.Lambda_sigma));
      },
      py::arg("model"), py::arg("data"), py::arg("frame"),
      py::arg("extra_joint_inertia") = py::none(), py::arg("compute_lambda") = true,
      "(M_sigma (n x n), J_gen (6 x n), Lambda_sigma (6 x 6)) of eqs. (21)-(24) for zero "
      "momentum, from data.M (call crba(q) first) and the pose of the last forward_kinematics(q). "
      "extra_joint_inertia (n) is added to the diagonal of M first.");
}

void BindConfigurationSpace(py::module_& m) {
  m.def(
      "integrate",
      [](const Model& model, const In& q, const In& dv) {
        py::array_t<double> out(model.nq);
        Eigen::Map<VectorX> q1(out.mutable_data(), model.nq);
        Integrate(model, Vec(q, "q", model.nq), Vec(dv, "dv", model.nv), q1);
        return out;
      },
      py::arg("model"), py::arg("q"), py::arg("dv"),
      "q (+) dv (nq): the base moves along the exponential map of its body twist.");
  m.def(
      "difference",
      [](const Model& model, const In& q0, const In& q1) {
        py::array_t<double> out(model.nv);
        Eigen::Map<VectorX> dv(out.mutable_data(), model.nv);
        Difference(model, Vec(q0, "q0", model.nq), Vec(q1, "q1", model.nq), dv);
        return out;
      },
      py::arg("model"), py::arg("q0"), py::arg("q1"), "q1 (-) q0 (nv), the inverse of integrate.");
  m.def(
      "normalize_configuration",
      [](const Model& model, const In& q) {
        VectorX out = Vec(q, "q", model.nq);
        NormalizeConfiguration(model, out);
        return Out(out);
      },
      py::arg("model"), py::arg("q"), "q with a unit base quaternion (a copy).");
}

}  // namespace

void BindDynamics(py::module_& m) {
  BindKinematics(m);
  BindInertiaAlgorithms(m);
  BindMomentumAndReduced(m);
  BindConfigurationSpace(m);
}

}  // namespace orbitank::python
