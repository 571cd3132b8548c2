# The tank's worth: a payload of 25 N (e.g. a captured part pulled by a tether to the bus, or a
# thruster plume) acts on the TCP while the arm carries it 0.3 m sideways, and is released before
# the arm returns; twice. The reaction of the tether acts on the bus (an internal force pair: the
# servicer is not pushed away). Along the path the nominal-mode K_c(q) (which follows Lambda(q))
# grows along the force, so the arm gets stiffer under load and softer without it: quasi-
# statically each cycle pumps -1/2 F^T (C_start - C_end) F (about 0.1 J) out of a loop that
# applies K_c(q) directly (docs/controllers.md, "The tank's worth"). With the tank that energy is
# paid from T (passive); constant stiffness never generates it; a small tank with little refill
# runs dry in the first cycle and falls back to K_c_const (37), and stays passive.
name: tank_worth
description: "25 N load carried 0.3 m and released, twice: no tank pumps energy, the tank pays"
duration: 16.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
trajectory:
  kind: waypoints
  start: 1.0
  max_linear_velocity: 0.2
  waypoints:
    - {position: [0.0, 0.3, 0.0], duration: 3.0, hold: 1.0}
    - {position: [0.0, 0.0, 0.0], duration: 3.0, hold: 0.5}
    - {position: [0.0, 0.3, 0.0], duration: 3.0, hold: 1.0}
    - {position: [0.0, 0.0, 0.0], duration: 3.0, hold: 0.5}
controller:
  observer_kind: p
plant:
  base_attitude_control: {enabled: true, max_torque: 30.0}
  # The load on the TCP (ramped on before each outward move, off after it) and its reaction on
  # the bus: -F at the bus origin plus the moment -r x F of the pair (r: mid-path TCP position).
  wrenches:
    - {kind: ramp, start: 0.2, duration: 0.5, wrench: [16.68, 17.17, 7.22, 0, 0, 0]}
    - {kind: ramp, start: 4.3, duration: 0.5, wrench: [-16.68, -17.17, -7.22, 0, 0, 0]}
    - {kind: ramp, start: 7.7, duration: 0.5, wrench: [16.68, 17.17, 7.22, 0, 0, 0]}
    - {kind: ramp, start: 11.8, duration: 0.5, wrench: [-16.68, -17.17, -7.22, 0, 0, 0]}
    - {kind: ramp, start: 0.2, duration: 0.5, frame: satellite_bus,
       wrench: [-16.68, -17.17, -7.22, 23.21, -14.4, -19.36]}
    - {kind: ramp, start: 4.3, duration: 0.5, frame: satellite_bus,
       wrench: [16.68, 17.17, 7.22, -23.21, 14.4, 19.36]}
    - {kind: ramp, start: 7.7, duration: 0.5, frame: satellite_bus,
       wrench: [-16.68, -17.17, -7.22, 23.21, -14.4, -19.36]}
    - {kind: ramp, start: 11.8, duration: 0.5, frame: satellite_bus,
       wrench: [16.68, 17.17, 7.22, -23.21, 14.4, 19.36]}
thresholds:
  max_position_error: 0.1     # the load deflects the soft impedance by 3-5 cm
variants:
  tank:
    # true energy -0.023 J; with the named ports -0.028 J over [2.7, 12.8] s (torque loop
    # +0.006, base reaction -0.067, null space -0.015 J in it): not explained by a port, issue
    # 10's -0.005 J is not met here (docs/results.md, "true-energy")
    thresholds: {min_tank_energy: 0.1, min_true_energy_margin: -0.031}
  no_tank:  # the counterexample: it must generate, true energy -0.18 J, -0.22 J with the ports
    controller: {tank: {enabled: false}}
    thresholds: {max_true_energy_margin: -0.1}
  constant_stiffness:
    controller: {stiffness_mode: constant, tank: {enabled: false}}
    thresholds: {min_interval_margin: -0.005}
  small_tank:                 # T(0) 0.3 J, 2 % of the dissipation refilled: runs dry, K_c_const
    controller: {tank: {initial_energy: 0.3, delta: 0.02}}
    thresholds: {min_tank_energy: 0.099, min_interval_margin: -0.005}  # with ports -0.0045 J
