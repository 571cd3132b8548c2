# Robustness as a statistic: the paper's point-to-point task (Figs. 4, 5) with the plant's link
# masses and inertias, joint stiffness, motor inertia and friction each off by up to +-20 %
# (uniform), torque-sensor noise drawn per run, a measurement delay of 0-2 control ticks, in both
# modes (impedance: the paper's 1 cm level; position: 1 mm), while the controller keeps the
# nominal model. 230 runs: with no failure they demonstrate 99 % success at 90 % confidence
# (orbitank campaign size 0.99 0.9); `require` makes that the exit code (2 unless demonstrated).
name: robustness_mc
description: "point-to-point, plant +-20 % (masses, stiffness, motor inertia, friction), sensor noise, delay 0-2 ticks, both modes"
base: point_to_point
runs: 230
seed: 2026
set:
  plant.sensors.theta.noise_stddev: 1.0e-5   # encoder [rad], as scenarios/robustness.yaml
  plant.sensors.dtheta.noise_stddev: 1.0e-3
  plant.sensors.dtau.noise_stddev: 5.0
  plant.sensors.base_position.noise_stddev: 1.0e-4
  plant.sensors.base_attitude.noise_stddev: 1.0e-5
parameters:
  variant: {choice: [impedance, position]}
  plant.perturbation.link_mass_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.stiffness_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.motor_inertia_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.friction_scale: {uniform: [0.8, 1.2]}
  plant.sensors.tau.noise_stddev: {normal: {mean: 0.05, stddev: 0.02, min: 0.0, max: 0.1}}   # [Nm]
  plant.sensors.delay_ticks: {integer: [0, 2]}
group_by: [variant]
worst: {count: 3, metrics: [max_position_error, passivity_margin, interval_margin]}
keep_series: worst_and_failing
require: {success: 0.99, confidence: 0.9}
