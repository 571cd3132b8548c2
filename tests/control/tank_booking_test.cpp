// Tank bookkeeping under noise (tank_booking.hpp): at standstill with white pose and twist
// noise the booked flows average to zero, where pairing each held force with the measured pose
// increment drains sigma^2 tr K per tick; without noise the booking is the held forces' work.
#include "orbitank/control/tank_booking.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <random>

namespace orbitank {
namespace {

TEST(TankBooking, WhiteNoiseAtStandstillBooksNoNetFlow) {
  const double dt = 2.5e-4, sp = 1e-4, sv = 1e-3;
  const Vector6 K = (Vector6() << 400, 400, 400, 100, 100, 100).finished();
  const Vector6 D = (Vector6() << 120, 120, 120, 5, 5, 5).finished();
  std::mt19937 rng(3);
  std::normal_distribution<double> np(0.0, sp), nv(0.0, sv);
  auto draw = [&](std::normal_distribution<double>& d) {
    Vector6 x;
    for (int i = 0; i < 6; ++i) x[i] = d(rng);
    return x;
  };
  Vector6 e = draw(np), v = draw(nv);
  const int ticks = 400000;
  double new_out = 0.0, new_in = 0.0, old_out = 0.0;
  for (int k = 0; k < ticks; ++k) {
    const Vector6 F_const = -K.cwiseProduct(e), F_damp = -D.cwiseProduct(v);
    const double U = 0.5 * e.dot(K.cwiseProduct(e));
    const Vector6 e1 = draw(np), v1 = draw(nv);
    const double U1 = 0.5 * e1.dot(K.cwiseProduct(e1));
    const TankBooking b = BookHeldForces(F_damp, Vector6::Zero(), F_const, v, v1, U1 - U, dt);
    new_out += b.p_out * dt;
    new_in += b.p_diss * dt;
    old_out += F_const.dot(e1 - e) + (U1 - U);  // the pose-increment booking it replaces
    e = e1;
    v = v1;
  }
  const double drain = sp * sp * K.sum();  // expected per tick of the old booking
  EXPECT_NEAR(old_out / ticks, drain, 0.05 * drain);
  EXPECT_LT(std::abs(new_out - new_in) / ticks, 0.01 * drain);
}

TEST(TankBooking, SmoothMotionBooksTheHeldForcesWork) {
  const double dt = 2.5e-4;
  const Vector6 v = (Vector6() << 0.1, -0.05, 0.02, 0.01, 0.0, -0.02).finished();
  const Vector6 D = Vector6::Constant(50.0);
  const Vector6 F_damp = -D.cwiseProduct(v);
  const Vector6 F_var = (Vector6() << 1, 2, 3, 0.1, 0.2, 0.3).finished();
  const TankBooking b = BookHeldForces(F_damp, F_var, Vector6::Zero(), v, v, 0.0, dt);
  EXPECT_NEAR(b.p_diss, v.dot(D.cwiseProduct(v)), 1e-12);  // e_d^T D e_d
  EXPECT_NEAR(b.p_var, F_var.dot(v), 1e-12);
  EXPECT_NEAR(b.p_out, F_var.dot(v), 1e-12);
  // A reversal (negative dissipation) is outflow, not a dropped inflow.
  const TankBooking r = BookHeldForces(F_damp, Vector6::Zero(), Vector6::Zero(), v, -v, 0.0, dt);
  EXPECT_EQ(r.p_diss, 0.0);
  EXPECT_NEAR(r.p_out, v.dot(D.cwiseProduct(v)), 1e-12);
}

}  // namespace
}  // namespace orbitank
