# Paper Figs. 4 and 5: a point-to-point trajectory (quintic in position, slerp in orientation,
# within the software velocity limits) and its Cartesian translation errors. The paper reports
# errors "in the order of magnitude of 1 cm" (impedance); the position mode with friction
# compensation should be far more accurate (target 1 mm).
name: point_to_point
description: "0.27 m point-to-point move with a 11.5 deg yaw, 5 s; impedance vs position mode"
figure: "Figs. 4, 5"
duration: 7.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
trajectory:
  kind: point_to_point
  start: 0.5
  position: [-0.15, 0.20, -0.10]
  rotation: [0.0, 0.0, 0.2]
  duration: 5.0
  scaling: quintic
controller:
  observer_kind: p
variants:
  impedance:
    controller: {mode: impedance}
    # paper: ~1 cm; true energy measured -0.0054 J, -0.0012 J with the named ports
    thresholds: {max_position_error: 0.01, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  position:
    controller: {mode: position, observer_kind: pi}
    thresholds: {max_position_error: 0.001}    # target: 1 mm
