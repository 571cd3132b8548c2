# Tank depletion: an 8 cm step of the desired position releases about 1/2 e^T (K_c - K_c_const) e
# = 0.6 J from the variable stiffness, and with delta = 0.1 only a tenth of the damping losses
# flow back: a 0.3 J tank runs down to epsilon. The valve gamma then fades the variable part out
# smoothly (the controller degrades to K_c_const, eq. (37)) with no torque jump, and the tank
# never goes below epsilon. The large-tank variant is the same task with energy to spare.
name: tank_depletion
description: "8 cm step with a 0.3 J tank (delta 0.1): fallback to K_c_const without torque jump"
duration: 4.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
trajectory:
  kind: step
  start: 0.3
  position: [0.0, 0.08, 0.0]
controller:
  observer_kind: p
  k_const_scale: 0.5
  tank: {initial_energy: 0.3, epsilon: 0.1, band: 0.1, delta: 0.1}
thresholds:
  min_tank_energy: 0.099        # epsilon (0.1 J), 1 mJ for the discrete bookkeeping
  min_passivity_margin: -0.05
  max_torque_jump: 2.0          # Nm per 0.25 ms tick, outside the step itself
variants:
  small_tank: {}
  large_tank:
    controller: {tank: {initial_energy: 10.0, max_energy: 20.0}}
