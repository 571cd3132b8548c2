#include "motor_friction.hpp"

#include <cmath>

#include "orbitank/common/error.hpp"

namespace orbitank::plant {

MotorFriction::MotorFriction(const std::vector<JointDrive>& drives, const PlantOptions& options) {
  params_.resize(drives.size());
  for (std::size_t j = 0; j < drives.size(); ++j) {
    MotorFrictionParams& mp = params_[j];
    mp.curve = drives[j].friction;
    mp.smooth_velocity = options.smooth_friction_velocity;
    const FrictionParams& p = mp.curve;
    ORBITANK_THROW_UNLESS(p.coulomb >= 0.0 && p.stiction >= 0.0 && p.viscous >= 0.0,
                          "plant: drive ", j, ": friction parameters must be >= 0 (coulomb ",
                          p.coulomb, ", stiction ", p.stiction, ", viscous ", p.viscous, ")");
    ORBITANK_THROW_UNLESS(p.stiction >= p.coulomb, "plant: drive ", j, ": stiction (", p.stiction,
                          ") must be >= coulomb (", p.coulomb, ")");
    ORBITANK_THROW_UNLESS(p.stribeck_velocity > 0.0, "plant: drive ", j,
                          ": stribeck_velocity must be > 0, got ", p.stribeck_velocity);
    if (!options.friction) {
      mp.law = FrictionLaw::kNone;
      continue;
    }
    switch (options.friction_model) {
      case FrictionModel::kFromRobot:
        mp.law =
            p.kind == FrictionParams::Kind::kLuGre ? FrictionLaw::kLuGre : FrictionLaw::kStickSlip;
        break;
      case FrictionModel::kStickSlip:
        mp.law = FrictionLaw::kStickSlip;
        break;
      case FrictionModel::kLuGre:
        mp.law = FrictionLaw::kLuGre;
        break;
      case FrictionModel::kSmooth:
        mp.law = FrictionLaw::kSmooth;
        break;
    }
    // Without any Coulomb/stiction level there is nothing to stick: plain viscous drag.
    if (p.stiction == 0.0 && mp.law != FrictionLaw::kSmooth) {
      mp.law = p.viscous > 0.0 ? FrictionLaw::kSmooth : FrictionLaw::kNone;
    }
    if (mp.law == FrictionLaw::kLuGre) {
      ORBITANK_THROW_UNLESS(p.coulomb > 0.0, "plant: drive ", j,
                            ": LuGre friction needs coulomb > 0, got ", p.coulomb);
      ORBITANK_THROW_UNLESS(p.lugre_sigma0 > 0.0 && p.lugre_sigma1 >= 0.0, "plant: drive ", j,
                            ": LuGre needs sigma0 > 0 and sigma1 >= 0, got ", p.lugre_sigma0, ", ",
                            p.lugre_sigma1);
    }
    if (mp.law == FrictionLaw::kSmooth) {
      ORBITANK_THROW_UNLESS(mp.smooth_velocity > 0.0,
                            "plant: smooth_friction_velocity must be > 0, got ",
                            mp.smooth_velocity);
    }
  }
}

double MotorFriction::StribeckCurve(int j, double w) const {
  const FrictionParams& p = params_[j].curve;
  const double r = w / p.stribeck_velocity;
  // Beyond 7 v_s the Stribeck hump is below 1e-21 of itself: skip the exp (hot in every stage).
  if (r * r > 49.0) return p.coulomb;
  return p.coulomb + (p.stiction - p.coulomb) * std::exp(-r * r);
}

double MotorFriction::SlipTorque(int j, double w, double s) const {
  return s * StribeckCurve(j, w) + params_[j].curve.viscous * w;
}

double MotorFriction::SmoothTorque(int j, double w) const {
  const MotorFrictionParams& p = params_[j];
  return StribeckCurve(j, w) * std::tanh(w / p.smooth_velocity) + p.curve.viscous * w;
}

void MotorFriction::LuGre(int j, double w, double z, double* z_dot, double* torque) const {
  const FrictionParams& p = params_[j].curve;
  const double g = StribeckCurve(j, w);  // > 0: coulomb > 0 is checked at construction
  *z_dot = w - p.lugre_sigma0 * std::abs(w) * z / g;
  *torque = p.lugre_sigma0 * z + p.lugre_sigma1 * (*z_dot) + p.viscous * w;
}

double MotorFriction::BristleEnergy(int j, double z) const {
  const MotorFrictionParams& p = params_[j];
  return p.law == FrictionLaw::kLuGre ? 0.5 * p.curve.lugre_sigma0 * z * z : 0.0;
}

}  // namespace orbitank::plant
