// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Spatial inertia of a rigid body (or a composite of bodies) about the origin of its frame,
// stored as mass m, first moment h = m c (c = centre of mass) and the 3x3 rotational inertia
// I_o about the frame origin (not the COM). 10 numbers instead of a dense 6x6.
//  Applied to a motion (v, w) it gives the momentum  (m v - h x w,  I_o w + h x v).
#include "orbitank/common/eigen_types.hpp"
#include "orbitank/spatial/body_inertia.hpp"
#include "orbitank/spatial/pose.hpp"

namespace orbitank::spatial {

struct Inertia {
  double m = 0.0;
  Vector3 h = Vector3::Zero();
  Matrix3 I = Matrix3::Zero();  ///< about the frame origin, frame axes

  /// From mass, COM and inertia about the COM (parallel-axis theorem): I_o = I_c + m(|c|^2 1 - c c^T).
  static Inertia FromBody(const BodyInertia& b) {
    Inertia out;
    out.m = b.mass;
    out.h = b.mass * b.com;
    out.I = b.inertia_com + b.mass * (b.com.squaredNorm() * Matrix3::Identity() - b.com * b.com.transpose());
    return out;
  }

  /// Momentum of motion (v, w): (m v - h x w, I w + h x v).
  void Apply(const Vector3& v, const Vector3& w, Vector3& f, Vector3& n) const {
    f = m * v - h.cross(w);
    n.noalias() = I * w;
    n += h.cross(v);
  }

  /// The same inertia expressed in the parent frame P, given X_PC = (R, p) (this is in C):
  /// h' = R h + m p,  I' = R I R^T - (p hr^T + hr p^T) + 2 (hr.p) 1 - m (p p^T - |p|^2 1), hr = R h.
  void AddToParent(const Pose& X_PC, Inertia& parent) const {
    const Vector3 hr = X_PC.R * h;
    const Vector3& p = X_PC.p;
    Matrix3 RI;
    RI.noalias() = X_PC.R * I;
    Matrix3 Ir;
    Ir.noalias() = RI * X_PC.R.transpose();
    const double diag = 2.0 * hr.dot(p) + m * p.squaredNorm();
    Ir.noalias() -= p * hr.transpose();
    Ir.noalias() -= hr * p.transpose();
    Ir.noalias() -= (m * p) * p.transpose();
    Ir.diagonal().array() += diag;
    parent.m += m;
    parent.h += hr + m * p;
    parent.I += Ir;
  }

  /// Dense 6x6 form [[m 1, -[h]x], [[h]x, I]] ([linear; angular]).
  Matrix6 ToMatrix() const {
    Matrix6 out;
    Matrix3 hx;
    hx << 0, -h.z(), h.y(), h.z(), 0, -h.x(), -h.y(), h.x(), 0;
    out.topLeftCorner<3, 3>() = m * Matrix3::Identity();
    out.topRightCorner<3, 3>() = -hx;
    out.bottomLeftCorner<3, 3>() = hx;
    out.bottomRightCorner<3, 3>() = I;
    return out;
  }
};

}  // namespace orbitank::spatial
