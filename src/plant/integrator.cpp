#include "integrator.hpp"

#include <cmath>

namespace orbitank::plant {
namespace {

// ad_xi V for se(3), [linear; angular]: [phi x v + rho x w; phi x w].
Vector6 AdSe3(const Vector6& xi, const Vector6& V) {
  Vector6 out;
  const Vector3 rho = xi.head<3>();
  const Vector3 phi = xi.tail<3>();
  out.head<3>() = phi.cross(V.head<3>()) + rho.cross(V.tail<3>());
  out.tail<3>() = phi.cross(V.tail<3>());
  return out;
}

}  // namespace

Matrix3 So3Exp(const Vector3& phi) {
  const double angle = phi.norm();
  Matrix3 K;
  K << 0, -phi.z(), phi.y(), phi.z(), 0, -phi.x(), -phi.y(), phi.x(), 0;
  double a, b;  // sin(t)/t, (1 - cos t)/t^2
  if (angle < 1e-4) {
    const double t2 = angle * angle;
    a = 1.0 - t2 / 6.0 + t2 * t2 / 120.0;
    b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
  } else {
    a = std::sin(angle) / angle;
    b = (1.0 - std::cos(angle)) / (angle * angle);
  }
  return Matrix3::Identity() + a * K + b * K * K;
}

void PoseExp(PoseChart chart, const Vector6& xi, Matrix3* dR, Vector3* dp) {
  const Vector3 rho = xi.head<3>();
  const Vector3 phi = xi.tail<3>();
  *dR = So3Exp(phi);
  if (chart == PoseChart::kSo3R3) {
    *dp = rho;
    return;
  }
  // SE(3): dp = V(phi) rho, V = 1 + (1 - cos t)/t^2 [phi]x + (t - sin t)/t^3 [phi]x^2.
  const double angle = phi.norm();
  double b, c;
  if (angle < 1e-4) {
    const double t2 = angle * angle;
    b = 0.5 - t2 / 24.0 + t2 * t2 / 720.0;
    c = 1.0 / 6.0 - t2 / 120.0 + t2 * t2 / 5040.0;
  } else {
    b = (1.0 - std::cos(angle)) / (angle * angle);
    c = (angle - std::sin(angle)) / (angle * angle * angle);
  }
  const Vector3 pr = phi.cross(rho);
  *dp = rho + b * pr + c * phi.cross(pr);
}

Vector6 LocalRate(PoseChart chart, const Vector6& xi, const Vector6& V) {
  if (chart == PoseChart::kSe3) {
    // dexp^-1_{-xi} V = sum_k B_k / k! (-ad_{-xi})^k ... = V + 1/2 ad V + 1/12 ad^2 V - 1/720 ad^4
    // V.
    const Vector6 a1 = AdSe3(xi, V);
    const Vector6 a2 = AdSe3(xi, a1);
    // |ad_xi| <= |rho| + |phi|: below 2e-4 the ad^4 term is < 1e-17 |V|, under rounding.
    const double r = xi.head<3>().norm() + xi.tail<3>().norm();
    if (r < 2e-4) return V + 0.5 * a1 + (1.0 / 12.0) * a2;
    const Vector6 a3 = AdSe3(xi, a2);
    const Vector6 a4 = AdSe3(xi, a3);
    return V + 0.5 * a1 + (1.0 / 12.0) * a2 - (1.0 / 720.0) * a4;
  }
  // kSo3R3: phi_dot = dexp^-1_{-phi}(w) on SO(3); p = p0 + R0 rho with p_dot = R v gives
  // rho_dot = exp([phi]x) v.
  const Vector3 phi = xi.tail<3>();
  const Vector3 w = V.tail<3>();
  const Vector3 a1 = phi.cross(w);
  const Vector3 a2 = phi.cross(a1);
  const Vector3 a4 = phi.cross(phi.cross(a2));
  Vector6 out;
  out.head<3>() = So3Exp(phi) * V.head<3>();
  out.tail<3>() = w + 0.5 * a1 + (1.0 / 12.0) * a2 - (1.0 / 720.0) * a4;
  return out;
}

LieRk4::LieRk4(int dim, std::vector<PoseBlock> blocks) : blocks_(std::move(blocks)) {
  for (VectorX& k : k_) k.setZero(dim);
  x_.setZero(dim);
  increment_.setZero(dim);
}

void LieRk4::Correct(const VectorX& x, VectorX& k) const {
  for (const PoseBlock& b : blocks_) {
    const Vector6 xi = x.segment<6>(b.offset);
    const Vector6 V = k.segment<6>(b.offset);
    k.segment<6>(b.offset) = LocalRate(b.chart, xi, V);
  }
}

void LieRk4::Step(OdeSystem& system, double t0, double h) {
  // Classical RK4 tableau (c = 0, 1/2, 1/2, 1; b = 1/6, 1/3, 1/3, 1/6) in local coordinates.
  x_.setZero();
  system.Derivative(t0, x_, k_[0]);  // at x = 0 dexp^-1 is the identity
  x_ = (0.5 * h) * k_[0];
  system.Derivative(t0 + 0.5 * h, x_, k_[1]);
  Correct(x_, k_[1]);
  x_ = (0.5 * h) * k_[1];
  system.Derivative(t0 + 0.5 * h, x_, k_[2]);
  Correct(x_, k_[2]);
  x_ = h * k_[2];
  system.Derivative(t0 + h, x_, k_[3]);
  Correct(x_, k_[3]);
  increment_ = (h / 6.0) * (k_[0] + 2.0 * k_[1] + 2.0 * k_[2] + k_[3]);
}

void LieRk4::Midpoint(OdeSystem& system, double t0, double h, VectorX* x_mid) {
  system.Derivative(t0 + h, increment_, k_[1]);
  Correct(increment_, k_[1]);
  // p(1/2) = (x0 + x1) / 2 + h / 8 (f0 - f1), x0 = 0 (k_[0] is still the rate at x = 0).
  *x_mid = 0.5 * increment_ + (0.125 * h) * (k_[0] - k_[1]);
}

}  // namespace orbitank::plant
