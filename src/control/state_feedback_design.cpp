#include "orbitank/control/state_feedback_design.hpp"

#include <array>
#include <cmath>
#include <sstream>

#include <Eigen/LU>

namespace orbitank {

namespace {

using Poly = std::array<double, 6>;  // c[0] + c[1] s + ... + c[5] s^5

// Remainder (degree <= 2) of p divided by the monic cubic s^3 + d[2] s^2 + d[1] s + d[0];
// the quotient (degree <= 2) into q.
Eigen::Vector3d Remainder(Poly p, const Eigen::Vector3d& d, Eigen::Vector3d* q = nullptr) {
  Eigen::Vector3d quot = Eigen::Vector3d::Zero();
  for (int k = 5; k >= 3; --k) {
    const double a = p[k];
    quot[k - 3] = a;
    p[k] = 0.0;
    for (int i = 0; i < 3; ++i) p[k - 3 + i] -= a * d[i];
  }
  if (q) *q = quot;
  return Eigen::Vector3d(p[0], p[1], p[2]);
}

}  // namespace

StateFeedbackDesign DesignStateFeedback(const TwoMassJoint& j, double omega, double zeta) {
  StateFeedbackDesign out;
  std::ostringstream why;
  if (!(std::isfinite(omega) && omega > 0.0 && std::isfinite(zeta) && zeta > 0.0 && j.M > 0.0 &&
        j.B > 0.0 && j.K > 0.0)) {
    out.reason = "needs omega, zeta, M, B, K > 0";
    return out;
  }
  const double g = 1.0 + j.k_T, M = j.M, B = j.B, K = j.K;
  // c(s) = c0 + k_p cp + k_d cd + k_i ci (header).
  const Poly c0 = {0.0, 0.0, K * j.k_D, K * B + K * M * g, M * j.k_D + K * M * j.k_S, M * B};
  const Poly cp = {0.0, g * K, 0.0, g * M, 0.0, 0.0};
  const Poly cd = {0.0, 0.0, g * K, 0.0, g * M, 0.0};
  const Poly ci = j.integrate_motor ? Poly{g * K, 0.0, g * M, 0.0, 0.0, 0.0}
                                    : Poly{g * K, 0.0, 0.0, 0.0, 0.0, 0.0};
  // d(s) = (s^2 + 2 zeta omega s + omega^2)(s + omega), monic.
  const double w = omega;
  const Eigen::Vector3d d(w * w * w, w * w * (1.0 + 2.0 * zeta), w * (1.0 + 2.0 * zeta));
  Eigen::Matrix3d A;
  A.col(0) = Remainder(cp, d);
  A.col(1) = Remainder(cd, d);
  A.col(2) = Remainder(ci, d);
  const Eigen::FullPivLU<Eigen::Matrix3d> lu(A);
  if (!lu.isInvertible()) {
    out.reason = "the pole-placement equations are singular";
    return out;
  }
  const Eigen::Vector3d k = lu.solve(-Remainder(c0, d));
  out.k_p = k[0];
  out.k_d = k[1];
  out.k_i = k[2];
  Poly c;
  for (int i = 0; i < 6; ++i) c[i] = c0[i] + k[0] * cp[i] + k[1] * cd[i] + k[2] * ci[i];
  Eigen::Vector3d q;  // c = d q + 0: the quadratic of the two remaining poles
  Remainder(c, d, &q);
  // q[2] s^2 + q[1] s + q[0] with q[2] = M B > 0: stable iff q[1], q[0] > 0.
  if (q[2] > 0.0 && q[0] > 0.0) {
    out.residual_frequency = std::sqrt(q[0] / q[2]);
    out.residual_damping = q[1] / (2.0 * std::sqrt(q[0] * q[2]));
  }
  if (!(q[2] > 0.0 && q[1] > 0.0 && q[0] > 0.0) || !k.allFinite() || out.k_i <= 0.0) {
    why << "bandwidth " << omega / (2.0 * 3.14159265358979323846) << " Hz (zeta " << zeta
        << ") cannot be placed on this joint (M " << M << ", B " << B << ", K " << K
        << "): the remaining torque-loop poles s^2 " << q[2] << " + s " << q[1] << " + " << q[0]
        << " are unstable" << (out.k_i <= 0.0 ? " and the integral gain is not positive" : "");
    out.reason = why.str();
    return out;
  }
  out.ok = true;
  return out;
}

}  // namespace orbitank
