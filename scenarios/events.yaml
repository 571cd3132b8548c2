# Timed events (docs/scenarios.md#events): changes a servicing task scripts during a run.
# stiffness_under_contact: the TCP presses a compliant wall (the interaction scenario's wall) and
# its stiffness doubles at t = 2 s, ramped over 0.2 s: the contact force rises from ~9 N to ~16 N,
# the tank pays the variable stiffness (no deficit, T >= epsilon), and the per-tick torque change
# stays at its normal size (a step of the same change: 25 Nm in one tick).
name: events
description: "timed events: the stiffness doubled while pressing a wall"
duration: 4.0
controller:
  observer_kind: p
variants:
  stiffness_under_contact:
    trajectory:
      kind: waypoints
      start: 0.3
      waypoints:
        - {position: [0.0, 0.0, -0.045], duration: 1.2, hold: 1.5}  # 1.5 cm into the wall
        - {position: [0.0, 0.0, 0.0], duration: 1.0}                # retract
    plant:
      base_attitude_control: {enabled: true, max_torque: 30.0}
      walls:   # 3 cm below the TCP's start, facing it
        - {anchor: frame_start, point: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0],
           stiffness: 3000, damping: 30, friction: 0.1}
    events:
      - {t: 2.0, stiffness: [1600, 1600, 1600, 400, 400, 400]}
    thresholds:
      min_contact_force: 13.0     # the doubled stiffness presses harder (~9 N before)
      max_contact_force: 40.0
      min_tank_energy: 0.1
      min_passivity_margin: -0.05
      min_true_energy_margin: -0.58  # measured -0.52 J: base reaction in contact (P.4)
      max_event_torque_jump: 0.25  # Nm per tick; the same change as a step: 25
      max_event_tcp_jump: 0.001    # the TCP error does not grow at the change
