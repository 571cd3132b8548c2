#pragma once
// Shared by the binding files of the orbitank Python module: pybind11 with its numpy/Eigen
// casters, the Bind* entry points of each file, and argument checks. Arrays are float64; vectors
// are 1-D, matrices 2-D in C order on output (docs/python.md, "Arrays").
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <string>

#include "orbitank/common/eigen_types.hpp"
#include "orbitank/common/enum_names.hpp"

namespace orbitank::python {

namespace py = pybind11;

/// A row-major 4x4 homogeneous transform (what numpy users expect from pose.matrix()).
using Matrix4 = Eigen::Matrix<double, 4, 4, Eigen::RowMajor>;
/// Row-major dynamic matrix: returned arrays are C-ordered.
using MatrixXR = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

void BindErrors(py::module_& m);
void BindModel(py::module_& m);
void BindDynamics(py::module_& m);
void BindInterface(py::module_& m);
void BindControl(py::module_& m);
void BindPlant(py::module_& m);
void BindRollout(py::module_& m);
void BindScenario(py::module_& m);

/// Raises ValueError "<name>: expected <want> values, got <got>" unless got == want.
void CheckSize(const char* name, Eigen::Index got, Eigen::Index want);
/// Raises ValueError unless the shape is rows x cols.
void CheckShape(const char* name, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                Eigen::Index want_cols);

Matrix4 ToMatrix4(const Isometry3& X);
/// A 4x4 rigid transform; raises ValueError unless its rotation is orthonormal (1e-9). Taken as a
/// dynamic matrix: pybind11's fixed-size caster trips -Wmaybe-uninitialized.
Isometry3 ToIsometry(const MatrixXR& T, const char* name);

/// The value of a named enum spelled as in the scenario files; ValueError listing the names.
template <NamedEnum E>
E ParseEnum(const std::string& name, const char* what) {
  E value{};
  if (FindEnum(name, &value)) return value;
  std::string known;
  for (const auto& [n, v] : EnumNamesOf(E{})) known += (known.empty() ? "" : ", ") + std::string(n);
  throw py::value_error(std::string(what) + ": expected one of " + known + ", got '" + name + "'");
}

/// A writable numpy-view property of a VectorX member. Assigning copies into it; with
/// fixed_size the size must stay (views of it then stay valid), else it may change.
template <class C>
void VectorProperty(py::class_<C>& cls, const char* name, VectorX C::*member, const char* doc,
                    bool fixed_size = true) {
  cls.def_property(
      name, [member](C& c) -> VectorX& { return c.*member; },
      [member, name, fixed_size](C& c, ConstRefVectorX x) {
        if (fixed_size) CheckSize(name, x.size(), (c.*member).size());
        c.*member = x;
      },
      py::return_value_policy::reference_internal, doc);
}

}  // namespace orbitank::python
