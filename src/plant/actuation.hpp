#pragma once
// Actuation stage: the motor side of eq. (1), u = B theta_dd + tau + tau_f.
//  - once per control tick: the command is checked, saturated (|u| <= max_motor_torque), rate
//    limited (|du| <= max_torque_rate dt) and held; the base attitude torque is held likewise;
//  - per RK stage: the friction torque tau_f and the motor acceleration theta_dd;
//  - per substep: the stick/slip switch of the hybrid friction law (motor_friction.hpp).
#include "orbitank/interface/measurement.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// False (and d->error set) when cmd has the wrong size or a non-finite torque.
bool AcceptCommand(const PlantModel& m, const Command& cmd, PlantData* d);
/// Saturates and rate-limits cmd.u into d->u and d->state.u; sets the info flags.
void HoldMotorTorque(const PlantModel& m, const Command& cmd, PlantData* d);
/// Injected actuator faults on the held torque (limp, torque limit, scale) and the motor brake
/// of a locked drive: its motor stops (the kinetic energy removed is booked as friction
/// dissipation) and stays at rest while the fault lasts.
void ApplyActuatorFaults(const PlantModel& m, PlantData* d);
/// Evaluates the base attitude control at the current state into d->tau_B (zero when off).
void HoldBaseTorque(const PlantModel& m, PlantData* d);

/// Friction tau_f (d->tauf_s), bristle rate (d->zdot_s) and theta_dd of (1) (d->ddth_s) at the
/// stage d->stage with joint torque d->tau_s; returns the power into the friction elements.
double MotorStage(const PlantModel& m, PlantData* d);

/// Substep start: a stuck motor breaks away when the static friction needed to hold it,
/// |u - tau|, exceeds the stiction level. Flags a LuGre step too coarse for substep h.
void BreakAway(const PlantModel& m, double h, PlantData* d);
/// Substep end: a slipping motor whose rate reversed (or reached zero) sticks when the load is
/// below stiction; the kinetic energy removed is booked as friction dissipation.
void StickOrSlip(const PlantModel& m, PlantData* d);

}  // namespace orbitank::plant
