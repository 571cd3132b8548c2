# The campaign of the tests: 8 runs of base.yaml with plant, sensor and tank dispersions.
name: small
base: base.yaml
runs: 4
seed: 7
grid:
  controller.stiffness_mode: [nominal, constant]
parameters:
  plant.perturbation.link_mass_scale: {uniform: [0.8, 1.2]}
  plant.perturbation.stiffness_scale: {normal: {mean: 1.0, stddev: 0.1, min: 0.8, max: 1.2}}
  plant.sensors.delay_ticks: {integer: [0, 2]}
  controller.tank.epsilon: {log_uniform: [0.05, 0.5]}
worst: {count: 2, metrics: [max_position_error, interval_margin]}
keep_series: worst
