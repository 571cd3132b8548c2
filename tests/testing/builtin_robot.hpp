#pragma once
// Terms of the built-in robot that the control tests share: the shaped motor inertia
// (I + K_T)^-1 B with Table 1's k_T, the full configuration at given joint angles, and the
// kinematics + CRBA at q with the world TCP Jacobian.
#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/robot/robot.hpp"

namespace orbitank::testing {

inline VectorX ShapedInertia(const Robot& r) {
  const VectorX kT = (VectorX(7) << 1.590, 4.966, 4.461, 2.495, 2.709, 1.940, 1.521).finished();
  return r.MotorInertia().cwiseQuotient(VectorX::Ones(7) + kT);
}

inline VectorX FullConfiguration(const Robot& r, const VectorX& joints) {
  VectorX q = r.model.Neutral();
  q.tail(7) = joints;
  return q;
}

/// ForwardKinematics and Crba at q on data; returns the world TCP Jacobian (6 x nv).
inline Matrix6X TcpJacobianAndMassMatrix(const Model& model, Data& data, const VectorX& q) {
  ForwardKinematics(model, data, q);
  Crba(model, data, q);
  Matrix6X J(6, model.nv);
  FrameJacobian(model, data, model.tcp_frame, ReferenceFrame::kWorld, J);
  return J;
}

}  // namespace orbitank::testing
