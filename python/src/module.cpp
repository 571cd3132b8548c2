// The extension module orbitank._orbitank; the package python/orbitank/ re-exports it.
#include "py_common.hpp"

#include <cmath>

namespace orbitank::python {

void CheckSize(const char* name, Eigen::Index got, Eigen::Index want) {
  if (got != want)
    throw py::value_error(std::string(name) + ": expected " + std::to_string(want) +
                          " values, got " + std::to_string(got));
}

void CheckShape(const char* name, Eigen::Index rows, Eigen::Index cols, Eigen::Index want_rows,
                Eigen::Index want_cols) {
  if (rows != want_rows || cols != want_cols)
    throw py::value_error(std::string(name) + ": expected shape (" + std::to_string(want_rows) +
                          ", " + std::to_string(want_cols) + "), got (" + std::to_string(rows) +
                          ", " + std::to_string(cols) + ")");
}

Matrix4 ToMatrix4(const Isometry3& X) { return X.matrix(); }

Isometry3 ToIsometry(const MatrixXR& T, const char* name) {
  CheckShape(name, T.rows(), T.cols(), 4, 4);
  const Matrix3 R = T.topLeftCorner<3, 3>();
  const bool rigid = T.allFinite() && (R.transpose() * R - Matrix3::Identity()).norm() < 1e-9 &&
                     std::abs(R.determinant() - 1.0) < 1e-9 &&
                     T.row(3).isApprox(Eigen::RowVector4d(0, 0, 0, 1));
  if (!rigid) throw py::value_error(std::string(name) + ": not a rigid 4x4 transform");
  Isometry3 X = Isometry3::Identity();
  X.linear() = R;
  X.translation() = T.topRightCorner<3, 1>();
  return X;
}

}  // namespace orbitank::python

PYBIND11_MODULE(_orbitank, m) {
  using namespace orbitank::python;
  m.doc() =
      "orbitank: passivity-based Cartesian impedance control of a free-floating elastic-joint "
      "space arm (C++ core). Arrays are float64 numpy arrays; see docs/python.md.";
  BindErrors(m);
  BindModel(m);
  BindDynamics(m);
  BindInterface(m);
  BindControl(m);
  BindPlant(m);
  BindRollout(m);
  BindScenario(m);
}
