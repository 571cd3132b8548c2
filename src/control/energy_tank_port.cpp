// Bookings of the energy tank port (32)-(35); see energy_tank_port.hpp.
#include "orbitank/control/energy_tank_port.hpp"

#include "orbitank/control/tank_booking.hpp"
#include "orbitank/interface/controller.hpp"

namespace orbitank {

EnergyTankPort::EnergyTankPort(const EnergyTankParams& params) : tank_(params) {}

void EnergyTankPort::Reset(const Matrix6& Lambda, bool keep_energy) {
  if (!keep_energy) tank_.Reset();
  have_prev_ = false;
  p_other_prev_ = 0.0;
  Lambda_ = Lambda_prev_ = Lambda;
  lambda_updated_ = false;
}

void EnergyTankPort::SetEnabled(bool on) {
  if (on && !enabled()) {
    have_prev_ = false;
    p_other_prev_ = 0.0;
  }
  tank_.SetEnabled(on);
}

void EnergyTankPort::InertiaUpdated(const Matrix6& Lambda) {
  Lambda_prev_ = Lambda_;
  Lambda_ = Lambda;
  lambda_updated_ = true;
}

bool EnergyTankPort::ReferenceJumped(const TankPortSample& x, double dt) const {
  Vector6 dXd;
  dXd.head<3>() = x.X_WD.translation() - Xd_prev_.translation();
  const Eigen::AngleAxisd ad_ref(Matrix3(x.X_WD.linear() * Xd_prev_.linear().transpose()));
  dXd.tail<3>() = ad_ref.angle() * ad_ref.axis();
  return (dXd - 0.5 * dt * (x.V_D + Vd_prev_)).norm() > kReferenceJumpTolerance;
}

void EnergyTankPort::Book(const TankPortSample& x, double dt, std::uint32_t* status) {
  // Work of the held forces with noise-robust displacements (tank_booking.hpp).
  const TankBooking booked = BookHeldForces(F_damp_prev_, F_var_prev_, F_const_prev_, e_dot_prev_,
                                            x.port, x.U - U_prev_, dt);
  p_diss_ = booked.p_diss;
  p_out_ = booked.p_out;
  if (lambda_updated_) {
    // (34): Lambda is held between model updates, so the change of 1/2 e_d^T Lambda e_d through
    // Lambda is the jump at the update, booked exactly here.
    p_out_ += 0.5 * x.e_dot.dot((Lambda_ - Lambda_prev_) * x.e_dot) / dt;
  }
  // Reserve for the next valve decision: what was booked beyond the variable force's work.
  p_other_prev_ = p_out_ - booked.p_var;
  const double deficit_before = tank_.deficit();
  tank_.Integrate(p_diss_, p_out_, dt);
  if (tank_.deficit() > deficit_before) *status |= kControlTankDeficit;
}

double EnergyTankPort::Gamma(const TankPortSample& x, const Vector6& F_var, double dt,
                             std::uint32_t* status) {
  const bool reference_jump = have_prev_ && ReferenceJumped(x, dt);
  if (have_prev_ && !reference_jump && enabled()) Book(x, dt, status);
  const double gamma = tank_.Gamma(x.port.dot(F_var), dt, p_other_prev_);  // (35)
  if (enabled()) {
    tank_.set_last_gamma(gamma);
    if (gamma < 1.0) *status |= kControlTankEmpty;
  }
  return gamma;
}

void EnergyTankPort::Report(const TankPortSample& x, const Vector6& F_damp, const Vector6& F_var,
                            const Vector6& F_const, double gamma, const Vector6& scale) {
  // The applied parts (the feed-forward Lambda x_dd_d is not counted).
  F_damp_prev_ = scale.cwiseProduct(F_damp);
  F_var_prev_ = scale.cwiseProduct(gamma * F_var);
  F_const_prev_ = scale.cwiseProduct(F_const);
  U_prev_ = x.U;
  e_dot_prev_ = x.port;
  Xd_prev_ = x.X_WD;
  Vd_prev_ = x.V_D;
  have_prev_ = true;
  lambda_updated_ = false;
}

}  // namespace orbitank
