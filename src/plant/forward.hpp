#pragma once
// Forward stage: the right-hand side of eqs. (1)-(3) at one RK stage, in the local coordinates
// of the step (integrator.hpp). Like MuJoCo's mj_forward, positions -> velocities -> forces ->
// accelerations: compose the stage state, then the transmission (3), the actuation (1), the
// external wrenches, the multibody dynamics (2), the free bodies, and the energy flows.
#include "integrator.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

class PlantOde final : public OdeSystem {
 public:
  PlantOde(const PlantModel& m, PlantData& d) : m_(m), d_(d) {}
  void Derivative(double t, const VectorX& x, VectorX& dx) override;

 private:
  void Compose(const VectorX& x);
  /// [base wrench; tau] + sum J_F^T F_ext of (2) into d_.tau_gen; returns the base-torque power.
  double GeneralizedForce();

  const PlantModel& m_;
  PlantData& d_;
};

}  // namespace orbitank::plant
