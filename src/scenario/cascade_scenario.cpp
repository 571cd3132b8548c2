#include "orbitank/scenario/cascade_scenario.hpp"

namespace orbitank {

const CascadeParams* CascadeOf(const Scenario& s) { return s.controller.As<CascadeParams>(); }

bool ImpedanceMode(const Scenario& s) {
  const CascadeParams* p = CascadeOf(s);
  return p != nullptr && p->initial_mode == ControlMode::kImpedance;
}

const EnergyTankParams* ActiveTank(const Scenario& s) {
  const CascadeParams* p = CascadeOf(s);
  return ImpedanceMode(s) && p->impedance.tank.enabled ? &p->impedance.tank : nullptr;
}

}  // namespace orbitank
