#include "orbitank/control/energy_tank.hpp"

#include <algorithm>
#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

namespace {
constexpr double kPi = 3.14159265358979323846;
}

EnergyTank::EnergyTank(const EnergyTankParams& p) : params_(p) {
  p.Validate(ParamPath("energy tank"));
  Reset();
}

void EnergyTank::Reset() {
  T_ = params_.initial_energy;
  p_in_ = p_out_ = E_in_ = E_out_ = deficit_ = 0.0;
  gamma_ = 1.0;
  sigma_ = 1.0;
}

double EnergyTank::state() const { return std::sqrt(2.0 * std::max(T_, 0.0)); }  // (32)

double EnergyTank::Sigma() const {
  const double lo = params_.max_energy - params_.band;
  if (T_ <= lo) return 1.0;
  if (T_ >= params_.max_energy) return 0.0;
  return 0.5 * (1.0 + std::cos(kPi * (T_ - lo) / params_.band));
}

double EnergyTank::Gamma(double p_var, double dt, double p_other) const {
  if (!params_.enabled) return 1.0;
  double g;
  if (T_ <= params_.epsilon) {
    g = 0.0;  // (35): w = 0 below epsilon
  } else if (T_ >= params_.epsilon + params_.band) {
    g = 1.0;
  } else {
    g = 0.5 * (1.0 - std::cos(kPi * (T_ - params_.epsilon) / params_.band));
  }
  // Discrete guard: one tick must not take T below epsilon, with the outflow the valve cannot
  // stop held in reserve.
  if (p_var > 0.0 && dt > 0.0) {
    const double reserve = std::isfinite(p_other) ? std::max(p_other, 0.0) * dt : 0.0;
    const double avail = std::max(T_ - params_.epsilon - reserve, 0.0);
    g = std::min(g, avail / (p_var * dt));
  }
  return std::max(0.0, std::min(1.0, g));
}

void EnergyTank::Integrate(double p_diss, double p_out, double dt) {
  sigma_ = Sigma();
  p_in_ = params_.enabled ? sigma_ * params_.delta * std::max(p_diss, 0.0) : 0.0;
  p_out_ = params_.enabled ? p_out : 0.0;
  if (!std::isfinite(p_in_) || !std::isfinite(p_out_)) {
    p_in_ = p_out_ = 0.0;
    return;
  }
  T_ += dt * (p_in_ - p_out_);  // (33) second row, written for T = x_t^2/2
  if (T_ < 0.0) {  // an outflow the valve could not stop: report it, never create energy silently
    deficit_ -= T_;
    T_ = 0.0;
  }
  // Upper bound (interpretation.md#tank): energy returned above T_max is dropped (a passive loss,
  // never a gain).
  T_ = std::min(T_, params_.max_energy);
  E_in_ += dt * p_in_;
  E_out_ += dt * p_out_;
}

}  // namespace orbitank
