// Configuration space of a floating-base tree: SE(3) x R^n. The base moves along the exponential
// map of its body twist (right multiplication), joints are Euclidean. Never q += v dt.
#include <cmath>

#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank {
namespace {

Matrix3 Skew(const Vector3& w) {
  Matrix3 S;
  S << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return S;
}

/// Left Jacobian V(w) of SO(3): exp of the twist (v, w) translates by V(w) v.
/// V = 1 + (1 - cos t)/t^2 [w] + (t - sin t)/t^3 [w]^2, t = |w|.
Matrix3 LeftJacobianSO3(const Vector3& w) {
  const double t2 = w.squaredNorm();
  const Matrix3 W = Skew(w);
  double a;
  double b;
  if (t2 < 1e-8) {
    a = 0.5 - t2 / 24.0;
    b = 1.0 / 6.0 - t2 / 120.0;
  } else {
    const double t = std::sqrt(t2);
    a = (1.0 - std::cos(t)) / t2;
    b = (t - std::sin(t)) / (t2 * t);
  }
  return Matrix3::Identity() + a * W + b * W * W;
}

/// V(w)^-1 = 1 - [w]/2 + (1/t^2 - (1 + cos t)/(2 t sin t)) [w]^2.
Matrix3 LeftJacobianSO3Inverse(const Vector3& w) {
  const double t2 = w.squaredNorm();
  const Matrix3 W = Skew(w);
  double c;
  if (t2 < 1e-8) {
    c = 1.0 / 12.0 + t2 / 720.0;
  } else {
    const double t = std::sqrt(t2);
    // (1 + cos t) / (2 t sin t) = cot(t/2) / (2 t): finite at t = pi
    c = 1.0 / t2 - std::cos(0.5 * t) / (2.0 * t * std::sin(0.5 * t));
  }
  return Matrix3::Identity() - 0.5 * W + c * W * W;
}

/// Unit quaternion of the rotation vector w.
Quaternion ExpSO3(const Vector3& w) {
  const double t = w.norm();
  const double half = 0.5 * t;
  // sin(t/2)/t, series for small t
  const double k = t < 1e-6 ? 0.5 - t * t / 48.0 : std::sin(half) / t;
  return Quaternion(std::cos(half), k * w.x(), k * w.y(), k * w.z());
}

/// Rotation vector of a unit quaternion (shortest: w >= 0 hemisphere).
Vector3 LogSO3(Quaternion qr) {
  if (qr.w() < 0.0) qr.coeffs() = -qr.coeffs();
  const Vector3 u = qr.vec();
  const double s = u.norm();
  // angle = 2 atan2(s, w); w/ s -> 0: 2 u / w (1 - s^2/(3 w^2))
  if (s < 1e-8) return (2.0 / qr.w()) * u;
  const double angle = 2.0 * std::atan2(s, qr.w());
  return (angle / s) * u;
}

}  // namespace

void Integrate(const Model& model, ConstRefVectorX q, ConstRefVectorX dv, RefVectorX q_out) {
  const int jq = model.joint_q_offset();
  const int jv = model.joint_v_offset();
  const int n = model.njoints;
  if (model.floating()) {
    const Eigen::Map<const Quaternion> quat_map(q.data() + 3);
    const Quaternion quat = quat_map.normalized();
    const Vector3 p = q.head<3>();
    const Vector3 v = dv.head<3>();
    const Vector3 w = dv.segment<3>(3);
    // X_new = X exp(dv): p' = p + R V(w) v, R' = R exp(w)
    const Vector3 p_new = p + quat * (LeftJacobianSO3(w) * v);
    Quaternion quat_new = quat * ExpSO3(w);
    quat_new.normalize();
    q_out.head<3>() = p_new;
    q_out.segment<4>(3) = quat_new.coeffs();  // x y z w
  }
  for (int j = 0; j < n; ++j) q_out[jq + j] = q[jq + j] + dv[jv + j];
}

void Difference(const Model& model, ConstRefVectorX q0, ConstRefVectorX q1, RefVectorX dv) {
  const int jq = model.joint_q_offset();
  const int jv = model.joint_v_offset();
  const int n = model.njoints;
  if (model.floating()) {
    const Quaternion quat0 = Eigen::Map<const Quaternion>(q0.data() + 3).normalized();
    const Quaternion quat1 = Eigen::Map<const Quaternion>(q1.data() + 3).normalized();
    // X0^-1 X1 = (R0^T R1, R0^T (p1 - p0)) = exp(dv)
    const Quaternion rel = quat0.conjugate() * quat1;
    const Vector3 w = LogSO3(rel);
    const Vector3 p_rel = quat0.conjugate() * Vector3(q1.head<3>() - q0.head<3>());
    dv.head<3>() = LeftJacobianSO3Inverse(w) * p_rel;
    dv.segment<3>(3) = w;
  }
  for (int j = 0; j < n; ++j) dv[jv + j] = q1[jq + j] - q0[jq + j];
}

void NormalizeConfiguration(const Model& model, RefVectorX q) {
  if (!model.floating()) return;
  const double norm = q.segment<4>(3).norm();
  if (norm > 0.0) {
    q.segment<4>(3) /= norm;
  } else {
    q.segment<4>(3) << 0.0, 0.0, 0.0, 1.0;
  }
}

}  // namespace orbitank
