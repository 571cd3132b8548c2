// SPDX-License-Identifier: BSD-3-Clause
#pragma once
// Bounds that refuse physically absurd values when a scenario is checked (`orbitank check` and
// `run` alike; docs/scenarios.md#bounds), each with its reason. The Validate functions of the
// plant's options and the scenario's robot build apply them.
#include "orbitank/model/model.hpp"

namespace orbitank::bounds {

/// Longest measurement delay [s] (plant.sensors.delay_ticks / control rate): 10 ms, 40 ticks at
/// 4 kHz, ten times the smallest delay margin of the torque loops (4.6 ticks, joints 5/6) and
/// three times the largest (13.4, docs/controllers.md "Delay margins"); a longer delay only shows
/// the instability that 5 ticks already show.
inline constexpr double kMaxSensorDelay = 0.01;
/// Longest extra delay of one channel (a `delay` fault) [s]: a reading a second old is a frozen
/// channel (kind `stuck`).
inline constexpr double kMaxFaultDelay = 1.0;
/// Lightest base body relative to its arm (the bodies after the base): at a tenth (2.561 kg for
/// the built-in 25.61 kg arm) the 5 cm step of Fig. 3 turns the base by about 15 deg, at 1/250
/// the run diverges; a servicer's bus is heavier than its arm.
inline constexpr double kMinBaseToArmMass = 0.1;
/// Largest factor of a perturbation scale (and smallest 1 / factor for those that must stay
/// > 0): it models the uncertainty of the robot file; ten times another mass, stiffness or
/// inertia is another robot (write its file).
inline constexpr double kMaxPerturbationScale = 10.0;

/// Largest noise standard deviation or quantum of a sensor channel, in its unit: beyond it the
/// channel no longer measures the task's motion (a 5 cm step, joint torques of some 10 Nm, a
/// base turning by tenths of a degree).
struct SensorNoiseBound {
  const char* channel;  ///< key under plant.sensors
  double max;           ///< rad, rad/s, Nm, Nm/s, m, rad, m/s, rad/s, N, Nm
};
inline constexpr SensorNoiseBound kMaxSensorNoise[] = {{"theta", 0.01},
                                                       {"dtheta", 1.0},
                                                       {"tau", 10.0},
                                                       {"dtau", 1000.0},
                                                       {"base_position", 0.05},
                                                       {"base_attitude", 0.05},
                                                       {"base_linear_velocity", 0.1},
                                                       {"base_angular_velocity", 0.1},
                                                       {"ft_force", 100.0},
                                                       {"ft_torque", 10.0}};

/// Mass of the arm: the bodies after the base (1..nbodies-1) [kg].
inline double ArmMass(const Model& m) {
  double mass = 0.0;
  for (std::size_t i = 1; i < m.inertia.size(); ++i) mass += m.inertia[i].mass;
  return mass;
}

}  // namespace orbitank::bounds
