#pragma once
// The mutable part of the plant (like Data for the rigid-body algorithms): the state, the
// energy ledger, the held inputs and every scratch buffer of the stages, sized once from a
// PlantModel so that the step allocates nothing.
#include <array>
#include <cstdint>
#include <vector>

#include "base_attitude_control.hpp"
#include "fault_stage.hpp"
#include "free_body.hpp"
#include "integrator.hpp"
#include "orbitank/interface/measurement.hpp"
#include "orbitank/model/data.hpp"
#include "orbitank/plant/energy_ledger.hpp"
#include "orbitank/plant/plant.hpp"
#include "orbitank/plant/plant_state.hpp"
#include "plant_model.hpp"
#include "sensors.hpp"
#include "slow_terms.hpp"

namespace orbitank::plant {

/// Wrench on a site at the current stage.
struct SiteWrench {
  Matrix6X J;                   ///< FrameJacobian, kWorld (6 x nv)
  Vector6 F = Vector6::Zero();  ///< total wrench on the robot at the frame origin, world axes
  Vector3 p = Vector3::Zero();  ///< multirate stage: the frame origin, world
  Vector3 v = Vector3::Zero();  ///< multirate stage: its velocity, world
  Vector6 V = Vector6::Zero();  ///< its twist J v, for the scripted wrenches' power
};

/// The robot's and the free bodies' state at one RK stage (or at the current time).
struct StageState {
  VectorX q, v, theta, dtheta, z;
  std::vector<BodyState> bodies;
};

struct PlantData {
  explicit PlantData(const PlantModel& m);

  // --- at the current time -------------------------------------------------------------------
  PlantState state;
  EnergyLedger ledger;
  Data data;                      ///< kinematics, momentum and energy at the current state
  VectorX tau;                    ///< joint torque (3) (n)
  VectorX tau_f;                  ///< friction torque (n)
  std::vector<BodyState> bodies;  ///< the free bodies (PlantModel::bodies)
  PlantStatus status = PlantStatus::kOk;
  PlantStepInfo info;
  std::array<char, 512> error{};

  // --- held inputs of the control period -----------------------------------------------------
  VectorX u;                         ///< applied motor torque (n)
  std::vector<std::uint8_t> locked;  ///< per joint: the motor brake is engaged (fault)
  Vector3 tau_B = Vector3::Zero();   ///< base attitude control torque, base axes
  BaseAttitudeControl attitude;

  // --- the RK step ---------------------------------------------------------------------------
  LieRk4 rk4;
  StageState origin;  ///< state at the substep start (x = 0)
  VectorX slip;       ///< stick/slip mode during the substep (n)
  bool in_step = false;
  double t0_step = 0.0, h_step = 0.0;
  SlowTerms slow;               ///< multirate: the rigid-body terms at the nodes of the period
  PlantState predicted_mid;     ///< multirate: the predictor's state at mid-period
  VectorX x_mid;                ///< multirate: its local coordinates
  std::vector<Vector3> site_p;  ///< multirate: wrench sites' origins at the substep start

  // --- stage scratch -------------------------------------------------------------------------
  Data stage_data;
  StageState stage;
  VectorX tau_s, tauf_s, ddth_s, zdot_s, tau_gen;
  std::vector<SiteWrench> sites;     ///< per PlantModel::sites
  std::vector<Vector6> body_wrench;  ///< per free body: [force; torque about its COM], world
  double contact_potential = 0.0;
  bool contact_active = false;
  VectorX last_ddq, last_ddth;  ///< accelerations of the last stage (torque-rate sensor)

  // --- failure rollback ----------------------------------------------------------------------
  PlantState backup;
  EnergyLedger backup_ledger;

  // --- sensors -------------------------------------------------------------------------------
  SensorModel sensors;
  Measurement ideal;
  Measurement last_sample;
  std::int64_t tick = 0;
  std::int64_t sensed_tick = -1;

  // --- injected faults (fault_stage.hpp) -----------------------------------------------------
  FaultInjector faults;
};

// The free bodies' states in a PlantState (which names the only one today: the target).
void BodiesFromState(const PlantState& s, std::vector<BodyState>* bodies);
void BodiesToState(const std::vector<BodyState>& bodies, PlantState* s);

}  // namespace orbitank::plant
