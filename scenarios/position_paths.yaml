# Position-mode paths beyond the paper's point-to-point (issue: the high-accuracy mode): an 8 cm
# circle through 16 waypoints (rest-to-rest segments), a 1 rad rotation with a 0.15 m translation
# and a path that takes joint 4 within 5 % of its range of its limit. The position mode must stay
# within 0.2 mm without passing a joint limit; the circle also runs in impedance mode for the
# comparison (paper: impedance ~1 cm level, position mode far more accurate).
name: position_paths
description: "position mode on an 8 cm circle, a 1 rad + 0.15 m move and a path near a joint limit"
figure: ""
duration: 13.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
trajectory:
  kind: waypoints
  start: 0.5
  waypoints:
    - {position: [-0.006090, 0.030615, 0.0], duration: 0.6}
    - {position: [-0.023431, 0.056569, 0.0], duration: 0.6}
    - {position: [-0.049385, 0.073910, 0.0], duration: 0.6}
    - {position: [-0.080000, 0.080000, 0.0], duration: 0.6}
    - {position: [-0.110615, 0.073910, 0.0], duration: 0.6}
    - {position: [-0.136569, 0.056569, 0.0], duration: 0.6}
    - {position: [-0.153910, 0.030615, 0.0], duration: 0.6}
    - {position: [-0.160000, 0.000000, 0.0], duration: 0.6}
    - {position: [-0.153910, -0.030615, 0.0], duration: 0.6}
    - {position: [-0.136569, -0.056569, 0.0], duration: 0.6}
    - {position: [-0.110615, -0.073910, 0.0], duration: 0.6}
    - {position: [-0.080000, -0.080000, 0.0], duration: 0.6}
    - {position: [-0.049385, -0.073910, 0.0], duration: 0.6}
    - {position: [-0.023431, -0.056569, 0.0], duration: 0.6}
    - {position: [-0.006090, -0.030615, 0.0], duration: 0.6}
    - {position: [0.000000, -0.000000, 0.0], duration: 0.6}
controller:
  mode: position
  observer_kind: pi
thresholds: {max_position_error: 0.0002}
variants:
  circle_position: {}
  circle_impedance:
    controller: {mode: impedance, observer_kind: p}
    thresholds: {max_position_error: 0.01, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  rotation_position:
    duration: 10.0
    trajectory:
      kind: point_to_point
      position: [0.0, 0.15, 0.0]
      rotation: [0.6, 0.6, 0.53]      # 1.0 rad about a skew axis
      duration: 8.0
      waypoints: []
  near_limit_position:
    duration: 9.0
    trajectory:
      kind: point_to_point
      position: [-0.20, 0.0, -0.15]
      rotation: [0.0, 0.0, 0.0]
      duration: 7.0
      waypoints: []
