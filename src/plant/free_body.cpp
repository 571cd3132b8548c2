#include "free_body.hpp"

namespace orbitank::plant {

FreeBody::FreeBody(double mass, const Matrix3& inertia)
    : mass_(mass), inertia_(inertia), inertia_inv_(inertia.inverse()) {}

void FreeBody::Compose(const BodyState& x0, const VectorX& x, int offset, BodyState* out) {
  Matrix3 dR;
  Vector3 dp;
  PoseExp(kChart, x.segment<6>(offset), &dR, &dp);
  out->R.noalias() = x0.R * dR;
  out->p = x0.p + x0.R * dp;
  out->V = x0.V + x.segment<6>(offset + 6);
}

void FreeBody::Rates(const BodyState& s, const Vector6& wrench_W, const Vector3& gravity,
                     VectorX& dx, int offset) const {
  // Newton-Euler about the COM, body axes.
  const Vector3 vb = s.V.head<3>();
  const Vector3 wb = s.V.tail<3>();
  const Vector3 f_b = s.R.transpose() * (wrench_W.head<3>() + mass_ * gravity);
  const Vector3 n_b = s.R.transpose() * wrench_W.tail<3>();
  dx.segment<6>(offset) = s.V;
  dx.segment<3>(offset + 6) = f_b / mass_ - wb.cross(vb);
  dx.segment<3>(offset + 9) = inertia_inv_ * (n_b - wb.cross(inertia_ * wb));
}

double FreeBody::KineticEnergy(const BodyState& s) const {
  const Vector3 vb = s.V.head<3>();
  const Vector3 wb = s.V.tail<3>();
  return 0.5 * mass_ * vb.squaredNorm() + 0.5 * wb.dot(inertia_ * wb);
}

double FreeBody::GravityPotential(const BodyState& s, const Vector3& gravity) const {
  return -(mass_ * gravity.dot(s.p));
}

Vector6 FreeBody::Momentum(const BodyState& s) const {
  const Vector3 p = mass_ * (s.R * s.V.head<3>());
  const Vector3 L = s.R * (inertia_ * s.V.tail<3>());
  Vector6 h;
  h.head<3>() = p;
  h.tail<3>() = s.p.cross(p) + L;
  return h;
}

}  // namespace orbitank::plant
