#pragma once
// Output stage, at the current state (after Reset and after every Step): the ground-truth
// kinematics, momentum and energy (Plant::data()), the joint torque (3) and the friction torque,
// the external wrenches, and the stored energies of the ledger.
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

void UpdateOutputs(const PlantModel& m, PlantData* d);

/// Total [linear; angular about the world origin] momentum of the robot and the free bodies.
Vector6 TotalMomentum(const PlantModel& m, const PlantData& d);

}  // namespace orbitank::plant
