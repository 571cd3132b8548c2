# Timed events (docs/scenarios.md#events): changes a servicing task scripts during a run.
# stiffness_under_contact: the TCP presses a compliant wall (the interaction scenario's wall) and
# its stiffness doubles at t = 2 s, ramped over 0.2 s: the contact force rises from ~9 N to ~16 N,
# the tank pays the variable stiffness (no deficit, T >= epsilon), and the per-tick torque change
# stays at its normal size (a step of the same change: 25 Nm in one tick).
name: events
description: "timed events: the stiffness doubled while pressing a wall, a mode switch during motion, a new goal"
duration: 4.0
# The built-in runs log at 25 Hz: a compact default output (docs/results.md#output-size); the
# step responses keep 100 Hz, `orbitank run --full-log` logs every control tick.
output: {log_rate_hz: 25}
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
      # true energy -0.52 J (base reaction in contact, P.4), with the named ports -0.0117 J: the
      # tank's residual in contact, as interaction/wall_tank (V1 -0.0135 J), not a named port
      min_true_energy_margin: -0.013
      max_event_torque_jump: 0.25  # Nm per tick; the same change as a step: 25
      max_event_tcp_jump: 0.001    # the TCP error does not grow at the change
  # A mode switch during motion: point_to_point's 0.27 m move (0.5-5.5 s) starts in impedance
  # mode, switches to position mode at t = 2.0 s and back to impedance at t = 4.0 s, both at
  # speed; each switch blends tau_d over mode_blend_time (0.05 s) with the integrator preloaded.
  # Survived: the TCP error bounded, no step of u at the switches (the switch back to impedance
  # changes u by 8x its per-tick change before it, 2x the fault-free run's largest: not a step).
  mode_switch_during_motion:
    duration: 7.0
    trajectory: {kind: point_to_point, start: 0.5, position: [-0.15, 0.20, -0.10],
                 rotation: [0.0, 0.0, 0.2], duration: 5.0}
    events:
      - {t: 2.0, mode: position}
      - {t: 4.0, mode: impedance}
    # Measured: max |e_p| 1.08 mm; per-tick torque change at the switches 0.019 / 0.31 Nm (0.04
    # Nm before the second one), |e_p| grows by 1.07 mm after the switch back. True energy
    # -0.035 J: position mode (2-4 s) is not passive by design (the joint position loop).
    thresholds: {max_position_error: 0.0015, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 min_true_energy_margin: -0.04, max_event_torque_jump: 0.4,
                 max_event_tcp_jump: 0.0015}
  # A new goal mid-motion: at t = 2.5 s (mid-way through point_to_point's move) the goal moves
  # to [0.05, 0.15, -0.05] (offset from the start), reached from the moving reference without a
  # jump in position, velocity or acceleration (goal_duration 2.5 s, stretched by the limits).
  new_goal_mid_motion:
    duration: 9.5
    trajectory: {kind: point_to_point, start: 0.5, position: [-0.15, 0.20, -0.10],
                 rotation: [0.0, 0.0, 0.2], duration: 5.0}
    events:
      - {t: 2.5, goal: [0.05, 0.15, -0.05], goal_duration: 2.5}
    # Measured: max |e_p| 1.52 mm; the move stretched to 5.9 s by the velocity limit; per-tick
    # torque change 0.13 Nm in the move (0.09 Nm before it); true energy -0.0054 J as
    # point_to_point/impedance.
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 min_true_energy_margin: -0.006, max_event_torque_jump: 0.15,
                 max_event_tcp_jump: 0.002}
