#include "orbitank/control/friction_observer.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank {

FrictionObserver::FrictionObserver(ConstRefVectorX B, ConstRefVectorX max_default,
                                   const FrictionObserverParams& params)
    : params_(params) {
  const int n = static_cast<int>(B.size());
  B_ = params.motor_inertia.size() ? VectorX(params.motor_inertia) : VectorX(B);
  max_ = params.max_estimate.size() ? VectorX(params.max_estimate) : VectorX(max_default);
  params.Validate(ParamPath("friction observer"), {n});
  ORBITANK_THROW_UNLESS(B_.size() == n && max_.size() == n, "friction observer: B and max_estimate ",
                        "need one value per joint");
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
  theta_n_.setZero(n);
  dtheta_n_.setZero(n);
  tau_f_hat_.setZero(n);
}

void FrictionObserver::Reset(ConstRefVectorX theta, ConstRefVectorX dtheta) {
  theta_n_ = theta;
  dtheta_n_ = dtheta;
  tau_f_hat_.setZero();
}

const VectorX& FrictionObserver::Estimate(ConstRefVectorX theta, ConstRefVectorX dtheta) {
  if (!params_.enabled) {
    tau_f_hat_.setZero();
    return tau_f_hat_;
  }
  // PI-type: tau_f_hat = -B [L_v (theta_dot - theta_n_dot) + L_p (theta - theta_n)]
  tau_f_hat_.array() =
      -B_.array() * (L_v_ * (dtheta - dtheta_n_).array() + L_p_ * (theta - theta_n_).array());
  tau_f_hat_ = tau_f_hat_.cwiseMax(-max_).cwiseMin(max_);  // saturation
  return tau_f_hat_;
}

void FrictionObserver::Propagate(ConstRefVectorX u_c, ConstRefVectorX tau, double dt) {
  // Nominal motor B theta_n_dd + tau = u_c, exact for inputs held over dt.
  for (int j = 0; j < theta_n_.size(); ++j) {
    const double acc = (u_c[j] - tau[j]) / B_[j];
    theta_n_[j] += dt * dtheta_n_[j] + 0.5 * dt * dt * acc;
    dtheta_n_[j] += dt * acc;
  }
}

}  // namespace orbitank
