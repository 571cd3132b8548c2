#pragma once
// Forward stage of the multirate step (docs/plant.md, "Integrator"): the right-hand side of
// eqs. (1)-(3) at one RK stage of the stiff part, with the rigid-body terms of (2) taken from
// the slow nodes (slow_terms.hpp) instead of a forward dynamics:
//   nu_dot = a(t) + M_s^-1(t) ([0; tau] + sum_F J_F(t)^T F_F(t))
// with tau of (3), the scripted wrenches and the contact forces at the stage, and a, M_s^-1, J_F
// interpolated between the nodes. A site's origin is its position at the substep start plus
// J_F(t) times the stage's increment of the coordinates (first order: the error is
// |dJ/dq| |dq|^2 per substep, and every period restarts from node 0's kinematics). The motor side
// (1), the free bodies and the energy flows are as in forward.hpp. Only the joint coordinates of q
// are composed (the base pose and the Jacobians enter through the nodes).
#include "external_wrenches.hpp"
#include "integrator.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

class SplitOde final : public OdeSystem {
 public:
  SplitOde(const PlantModel& m, PlantData& d) : m_(m), d_(d) {}
  void Derivative(double t, const VectorX& x, VectorX& dx) override;

 private:
  void Compose(const VectorX& x);
  /// The wrench sites' Jacobians at the stage (interpolated between the nodes).
  void SiteJacobians(const double w[3]);
  /// [tau_B; tau] + sum J(t)^T F of the scripted and contact wrenches into d_.tau_gen (when
  /// FullInverse), the free bodies' reactions into d_.body_wrench; returns the powers.
  WrenchPowers FastForce(double t, const VectorX& x, const double w[3]);

  const PlantModel& m_;
  PlantData& d_;
};

/// After a multirate substep ending at t_end with increment dx: the wrench sites' origins
/// (d->site_p) advanced to first order, J(t_end) dx. No allocation.
void AdvanceSitePositions(const PlantModel& m, double t_end, const VectorX& dx, PlantData* d);

}  // namespace orbitank::plant
