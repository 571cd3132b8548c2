#include "orbitank/plant/energy_ledger.hpp"

namespace orbitank {

double EnergyLedger::Total() const {
  return kinetic_links + kinetic_motors + kinetic_target + spring_potential + gravity_potential +
         contact_potential + friction_potential;
}

double EnergyLedger::NetInput() const {
  return actuator_work + base_control_work + external_work - friction_dissipation -
         damping_dissipation - contact_dissipation;
}

double EnergyLedger::Residual() const { return (Total() - initial_energy) - NetInput(); }

void EnergyLedger::AddFlows(const double* flows) {
  actuator_work += flows[kActuator];
  base_control_work += flows[kBaseControl];
  external_work += flows[kExternal];
  friction_dissipation += flows[kFriction];
  damping_dissipation += flows[kDamping];
  contact_dissipation += flows[kContact];
}

void EnergyLedger::Restart() {
  actuator_work = base_control_work = external_work = 0.0;
  friction_dissipation = damping_dissipation = contact_dissipation = 0.0;
  initial_energy = Total();
}

}  // namespace orbitank
