# Interaction: approach and push a compliant wall (fixed in space) and a free-floating target
# (a 20 kg sphere), pressing 1.5 cm beyond the surface, then slide along the wall and retract.
# The stiffness K_c(q) varies with the configuration (nominal mode, docs/interpretation.md#table-2);
# with the tank its variation is paid from the tank (passive), without it K_c(q) is applied
# directly.
# In orbit the contact force also pushes and spins the whole servicer (a 9 N push for 2 s, 1.5 m
# from the system's centre of mass, spins the 800 kg base at ~4 deg/s, and the arm ends up
# stretched into a singularity): the satellite holds its attitude during contact (P.4, "actively
# compensated by satellite"), and the push is short and soft.
name: interaction
description: "push a compliant wall / a floating target 1.5 cm deep, slide, retract; tank vs no tank"
duration: 5.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
trajectory:
  kind: waypoints
  start: 0.3
  waypoints:
    - {position: [0.0, 0.0, -0.045], duration: 1.2, hold: 0.5}   # 3 cm to the surface + 1.5 cm in
    - {position: [0.0, 0.04, -0.045], duration: 1.0, hold: 0.2}  # slide along the surface
    - {position: [0.0, 0.04, 0.0], duration: 1.0}                # retract
controller:
  observer_kind: p
plant:
  base_attitude_control: {enabled: true, max_torque: 30.0}
  walls:   # 3 cm below the TCP's start, facing it
    - {anchor: frame_start, point: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0], stiffness: 3000,
       damping: 30, friction: 0.1}
thresholds:
  min_contact_force: 5.0      # contact really happened
  max_contact_force: 40.0
variants:
  wall_tank:
    # true energy -0.30 J: pressing the wall, law (36)'s spring pushes the bus (base reaction,
    # P.4, a named port); with the ports -0.0117 J (8000 N/m: -0.0125, 20000 N/m: -0.0120):
    # the tank's residual in contact (V1 -0.0147 J; without the tank -0.0001 J), not a port
    thresholds: {min_tank_energy: 0.1, min_passivity_margin: -0.05, min_true_energy_margin: -0.013}
  wall_no_tank:
    controller: {tank: {enabled: false}}
  target_tank:
    plant:   # a sphere whose top is 3 cm below the TCP's start
      walls: []
      target: {enabled: true, anchor: frame_start, position: [0.0, 0.0, -0.23], radius: 0.2,
               mass: 20, inertia: [0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5], stiffness: 3000, damping: 30}
    thresholds: {min_tank_energy: 0.1, min_passivity_margin: -0.05, min_contact_force: 1.0}
  target_no_tank:
    controller: {tank: {enabled: false}}
    plant:
      walls: []
      target: {enabled: true, anchor: frame_start, position: [0.0, 0.0, -0.23], radius: 0.2,
               mass: 20, inertia: [0.5, 0, 0, 0, 0.5, 0, 0, 0, 0.5], stiffness: 3000, damping: 30}
    thresholds: {min_contact_force: 1.0}
