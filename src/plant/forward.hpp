#pragma once
// Forward stage: the right-hand side of eqs. (1)-(3) at one RK stage, in the local coordinates
// of the step (integrator.hpp). Like MuJoCo's mj_forward, positions -> velocities -> forces ->
// accelerations: compose the stage state, then the transmission (3), the actuation (1), the
// external wrenches, the multibody dynamics (2), the free bodies, and the energy flows.
#include "external_wrenches.hpp"
#include "integrator.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// The stage's tail, shared by both integrators (forward.cpp, split_forward.cpp): the free
/// bodies' rates and the energy flows into dx, integrated with the same quadrature as the state.
void StageBodiesAndFlows(const PlantModel& m, PlantData& d, double p_base, const WrenchPowers& p,
                         double p_fric, VectorX& dx);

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
