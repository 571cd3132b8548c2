#include "orbitank/control/friction_observer.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

namespace {
// Cutoff of the |theta_dot| filter of the standstill detection: sensor noise averages out, a
// stop is seen within ~10 ms.
constexpr double kSpeedFilterHz = 20.0;
}  // namespace

FrictionObserver::FrictionObserver(ConstRefVectorX B, ConstRefVectorX max_default,
                                   const FrictionObserverParams& params)
    : params_(params) {
  const int n = static_cast<int>(B.size());
  B_ = params.motor_inertia.size() ? VectorX(params.motor_inertia) : VectorX(B);
  max_ = params.max_estimate.size() ? VectorX(params.max_estimate) : VectorX(max_default);
  params.Validate(ParamPath("friction observer"), {n});
  ORBITANK_THROW_UNLESS(B_.size() == n && max_.size() == n,
                        "friction observer: B and max_estimate ", "need one value per joint");
  for (int j = 0; j < n; ++j) {
    ORBITANK_THROW_UNLESS(std::isfinite(B_[j]) && B_[j] > 0.0, "friction observer: motor inertia[",
                          j, "] = ", B_[j], " must be > 0");
    ORBITANK_THROW_UNLESS(std::isfinite(max_[j]) && max_[j] >= 0.0,
                          "friction observer: max_estimate[", j, "] = ", max_[j], " must be >= 0");
  }
  const double omega_o = params.omega_o();
  if (params.kind == FrictionObserverParams::Kind::kPIType) {
    L_v_ = 2.0 * params.zeta_o * omega_o;
    L_p_ = omega_o * omega_o;
  } else {
    L_v_ = omega_o;
    L_p_ = 0.0;
  }
  for (VectorX* v : {&theta_n_, &dtheta_n_, &tau_f_hat_, &offset_, &speed_, &theta_, &dtheta_}) {
    v->setZero(n);
  }
  still_.setConstant(n, false);
  hold_.setConstant(n, true);
}

void FrictionObserver::Reset(ConstRefVectorX theta, ConstRefVectorX dtheta) {
  theta_n_ = theta;
  dtheta_n_ = dtheta;
  theta_ = theta;
  dtheta_ = dtheta;
  speed_ = dtheta.cwiseAbs();
  tau_f_hat_.setZero();
  offset_.setZero();
  still_.setConstant(false);
}

const VectorX& FrictionObserver::Estimate(ConstRefVectorX theta, ConstRefVectorX dtheta) {
  if (!params_.enabled) {
    tau_f_hat_.setZero();
    return tau_f_hat_;
  }
  theta_ = theta;
  dtheta_ = dtheta;
  // PI-type: tau_f_hat = -B [L_v (theta_dot - theta_n_dot) + L_p (theta - theta_n)] (+ offset)
  tau_f_hat_.array() = offset_.array() - B_.array() * (L_v_ * (dtheta - dtheta_n_).array() +
                                                       L_p_ * (theta - theta_n_).array());
  tau_f_hat_ = tau_f_hat_.cwiseMax(-max_).cwiseMin(max_);  // saturation
  return tau_f_hat_;
}

void FrictionObserver::Propagate(ConstRefVectorX u_c, ConstRefVectorX tau, double dt) {
  const double v_still = params_.standstill_velocity;
  const double a = 1.0 - std::exp(-dt * 2.0 * 3.14159265358979323846 * kSpeedFilterHz);
  const double leak = std::exp(-dt / params_.leak_time);
  for (int j = 0; j < theta_n_.size(); ++j) {
    speed_[j] += a * (std::abs(dtheta_[j]) - speed_[j]);
    still_[j] = hold_[j] && v_still > 0.0 && speed_[j] < v_still &&
                std::abs(u_c[j] - tau[j]) < params_.standstill_effort;
    if (still_[j]) {
      // Standstill: the estimate moves into the offset (continuous), the nominal motor follows
      // the measured one, and the offset leaks (no windup against stiction).
      offset_[j] = leak * tau_f_hat_[j];
      theta_n_[j] = theta_[j];
      dtheta_n_[j] = dtheta_[j];
      continue;
    }
    offset_[j] *= leak;
    // Nominal motor B theta_n_dd + tau = u_c, exact for inputs held over dt.
    const double acc = (u_c[j] - tau[j]) / B_[j];
    theta_n_[j] += dt * dtheta_n_[j] + 0.5 * dt * dt * acc;
    dtheta_n_[j] += dt * acc;
  }
}

}  // namespace orbitank
