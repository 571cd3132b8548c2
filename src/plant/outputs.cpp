#include "outputs.hpp"

#include "actuation.hpp"
#include "external_wrenches.hpp"
#include "orbitank/dynamics/algorithms.hpp"

namespace orbitank::plant {
namespace {

// Stored energies of the ledger at the current state (d.data and d.bodies up to date).
void StoredEnergies(const PlantModel& m, const PlantData& d, EnergyLedger* ledger) {
  const PlantState& s = d.state;
  ledger->kinetic_links = d.data.kinetic_energy;
  double e_motor = 0.0, e_bristle = 0.0;
  for (int j = 0; j < m.n; ++j) {
    e_motor += 0.5 * m.B[j] * s.dtheta[j] * s.dtheta[j];
    e_bristle += m.friction.BristleEnergy(j, s.friction_z[j]);
  }
  ledger->kinetic_motors = e_motor;
  ledger->friction_potential = e_bristle;
  ledger->spring_potential = m.joint.Potential(s.theta, s.q.tail(m.n));
  const Vector3& g = m.model().gravity;
  ledger->gravity_potential = -d.data.mass_total * g.dot(d.data.com_W);
  ledger->contact_potential = d.contact_potential;
  ledger->kinetic_target = 0.0;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) {
    ledger->kinetic_target += m.bodies[b].KineticEnergy(d.bodies[b]);
    ledger->gravity_potential += m.bodies[b].GravityPotential(d.bodies[b], g);
  }
}

}  // namespace

void UpdateOutputs(const PlantModel& m, PlantData* d) {
  const Model& model = m.model();
  const PlantState& s = d->state;
  ForwardKinematics(model, d->data, s.q, s.v);
  ComputeMomentumAndEnergy(model, d->data, s.q, s.v);
  m.joint.Torque(s.theta, s.q.tail(m.n), s.dtheta, s.v.tail(m.n), d->tau);
  // Friction at the current state (the same laws as in the stages).
  d->stage.theta = s.theta;
  d->stage.dtheta = s.dtheta;
  d->stage.z = s.friction_z;
  d->tau_s = d->tau;
  d->slip = s.slip;
  d->u = s.u;
  MotorStage(m, d);
  d->tau_f = d->tauf_s;
  // Contact and scripted wrenches at the current state (for ExternalWrenchOnTcp, contact energy).
  BodiesFromState(s, &d->bodies);
  ExternalWrenches(m, d->data, s.t, s.v, d->bodies, d);
  d->info.contact = d->contact_active;
  StoredEnergies(m, *d, &d->ledger);
}

Vector6 TotalMomentum(const PlantModel& m, const PlantData& d) {
  Vector6 h = d.data.h_W;
  for (std::size_t b = 0; b < m.bodies.size(); ++b) h += m.bodies[b].Momentum(d.bodies[b]);
  return h;
}

}  // namespace orbitank::plant
