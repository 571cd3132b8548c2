# Robustness as a statistic: the paper's point-to-point task (Figs. 4, 5) with the plant's link
# masses and inertias, joint stiffness, motor inertia and friction each off by up to +-20 %
# (uniform), torque-sensor noise drawn per run, a measurement delay of 0-2 control ticks, in both
# modes (impedance: the paper's 1 cm level; position: 1 mm), while the controller keeps the
# nominal model. 230 runs: with no failure they demonstrate 99 % success at 90 % confidence
# (orbitank campaign size 0.99 0.9).
name: robustness_mc
description: "point-to-point, plant +-20 % (masses, stiffness, motor inertia, friction), sensor noise, delay 0-2 ticks, both modes"
base: point_to_point
runs: 230
seed: 2026
set:
  sensors.theta_noise: 1.0e-5          # encoder [rad], as scenarios/robustness.yaml
  sensors.dtheta_noise: 1.0e-3
  sensors.dtau_noise: 5.0
  sensors.base_position_noise: 1.0e-4
  sensors.base_attitude_noise: 1.0e-5
parameters:
  variant: {choice: [impedance, position]}
  perturbation.link_mass_scale: {uniform: [0.8, 1.2]}
  perturbation.stiffness_scale: {uniform: [0.8, 1.2]}
  perturbation.motor_inertia_scale: {uniform: [0.8, 1.2]}
  perturbation.friction_scale: {uniform: [0.8, 1.2]}
  sensors.tau_noise: {normal: {mean: 0.05, stddev: 0.02, min: 0.0, max: 0.1}}   # [Nm]
  sensors.delay_ticks: {integer: [0, 2]}
group_by: [variant]
worst: {count: 3, metrics: [max_position_error, passivity_margin, interval_margin]}
keep_series: worst_and_failing
