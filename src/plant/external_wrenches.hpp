#pragma once
// External-wrench stage: the F_ext of eq. (2) at one state. Scripted wrenches (time profiles
// of PlantOptions::wrenches) and compliant contacts (walls, and the spheres of the free bodies,
// contact.hpp) act on the robot's wrench sites; a sphere contact's reaction acts on its body.
#include <vector>

#include "free_body.hpp"
#include "orbitank/model/data.hpp"
#include "plant_data.hpp"
#include "plant_model.hpp"

namespace orbitank::plant {

/// Factor in [0, 1] of a scripted wrench at time t.
double ProfileScale(const ExternalWrenchScript& w, double t);

struct WrenchPowers {
  double external = 0.0;             ///< F^T V_F of the scripted wrenches [W]
  double contact_dissipation = 0.0;  ///< [W], >= 0
};

/// Fills d->sites (J, F), d->body_wrench, d->contact_potential and d->contact_active at the
/// robot kinematics `kin` (frame placements of q done), velocity v and free-body states
/// `bodies`, at time t. No allocation.
/// `scripted` = false leaves the scripted wrenches out (the multirate step adds them per stage).
WrenchPowers ExternalWrenches(const PlantModel& m, const Data& kin, double t, const VectorX& v,
                              const std::vector<BodyState>& bodies, PlantData* d,
                              bool scripted = true);

/// Adds the scripted wrenches at script time t_eval to d->sites[].F (their J set) and their
/// power at velocity v to powers->external. No allocation.
void ScriptedWrenches(const PlantModel& m, double t_eval, const VectorX& v, PlantData* d,
                      WrenchPowers* powers);

/// The time at which the scripts are read at stage time t: inside an RK step, strictly inside
/// the substep (an edge on a substep boundary belongs wholly to one side).
double ScriptTime(const PlantData& d, double t);

}  // namespace orbitank::plant
