#include "orbitank/control/orientation_error.hpp"

#include <algorithm>
#include <cmath>

namespace orbitank {

namespace {
Matrix3 Skew(const Vector3& a) {
  Matrix3 S;
  S << 0.0, -a.z(), a.y(), a.z(), 0.0, -a.x(), -a.y(), a.x(), 0.0;
  return S;
}
}  // namespace

Quaternion OrientationErrorQuaternion(const Matrix3& R, const Matrix3& R_d) {
  Quaternion q_e(R * R_d.transpose());
  q_e.normalize();
  if (q_e.w() < 0.0) q_e.coeffs() = -q_e.coeffs();  // hemisphere eta >= 0
  return q_e;
}

PoseError ComputePoseError(const Isometry3& X, const Isometry3& X_d) {
  PoseError err;
  const Quaternion q_e = OrientationErrorQuaternion(X.linear(), X_d.linear());
  const Vector3 eps = q_e.vec();
  err.eta = q_e.w();
  err.e.head<3>() = X.translation() - X_d.translation();
  err.e.tail<3>() = 2.0 * eps;  // (5) orientation part: e_o = 2 eps
  err.T = err.eta * Matrix3::Identity() - Skew(eps);
  err.angle = 2.0 * std::atan2(eps.norm(), std::max(err.eta, 0.0));
  return err;
}

Vector6 PoseErrorRate(const PoseError& err, const Vector6& twist_error) {
  Vector6 r;
  r.head<3>() = twist_error.head<3>();
  r.tail<3>() = err.T * twist_error.tail<3>();
  return r;
}

Vector6 PoseErrorWrench(const PoseError& err, const Vector6& f) {
  Vector6 w;
  w.head<3>() = f.head<3>();
  w.tail<3>() = err.T.transpose() * f.tail<3>();
  return w;
}

}  // namespace orbitank
