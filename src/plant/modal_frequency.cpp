#include "orbitank/plant/modal_frequency.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "orbitank/dynamics/algorithms.hpp"
#include "orbitank/model/data.hpp"

namespace orbitank {

double StiffestModalFrequency(const Robot& robot, ConstRefVectorX q_joints) {
  const Model& model = robot.model;
  const int n = model.njoints, nv = model.nv, off = model.joint_v_offset();
  Data data(model);
  VectorX q = model.Neutral();
  q.segment(model.joint_q_offset(), n) = q_joints;
  const MatrixX M_s = Crba(model, data, q);  // (4), base included on a floating base
  const VectorX K = robot.Stiffness(), B = robot.MotorInertia();
  MatrixX M_tot = MatrixX::Zero(nv + n, nv + n), K_tot = MatrixX::Zero(nv + n, nv + n);
  M_tot.topLeftCorner(nv, nv) = M_s;
  M_tot.bottomRightCorner(n, n) = B.asDiagonal();
  for (int i = 0; i < n; ++i) {  // (3): tau = K (theta - q)
    const int a = off + i, b = nv + i;
    K_tot(a, a) = K_tot(b, b) = K[i];
    K_tot(a, b) = K_tot(b, a) = -K[i];
  }
  const Eigen::GeneralizedSelfAdjointEigenSolver<MatrixX> eig(K_tot, M_tot, Eigen::EigenvaluesOnly);
  return std::sqrt(std::max(0.0, eig.eigenvalues().maxCoeff()));
}

int SubstepsFor(double omega_max, double control_rate, double max_omega_h, int minimum) {
  const int needed = static_cast<int>(std::ceil(omega_max / (control_rate * max_omega_h) - 1e-12));
  return std::max(minimum, needed);
}

}  // namespace orbitank
