# Built-in fault scenarios (issue 12; docs/scenarios.md#faults): the point-to-point task of
# Figs. 4/5 with one injected fault each, at mid-path (t = 3.0 s of the 0.5-5.5 s motion).
# Thresholds say what "survived" means: the task tracked (max |p - p_d| over the whole run,
# the fault's transient included), the tank above epsilon and the loop passive, no torque jump
# beyond a bound per tick; a NaN torque or a diverged run fails every one of them. Measured
# figures (docs/results.md#faults): the limits are the measured values with a margin.
name: faults
description: "point_to_point with a locked joint 3, a limp joint 5, NaN torque of joint 2, a navigation dropout"
extends: point_to_point
variants:
  # Lock detected 0.52 s after the brake (the other joints take over its share meanwhile);
  # max |e_p| 0.81 mm. Torque jumps: 8.2 Nm on joint 3 itself when its motor stops, 14 Nm when
  # its command drops to 0 at the detection; joint 1 steps by 2.0 Nm at the switch (the law
  # with 6 joints; normal per-tick change 0.09 Nm).
  lock3_impedance:
    controller: {mode: impedance}
    faults: [{kind: lock, joint: 3, start: 3.0}]
    thresholds: {max_position_error: 0.0015, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 max_torque_jump: 15.0}
  # Detected after 20 ms; max |e_p| 0.59 mm. Joint 3's command falls by 25 Nm at the detection
  # (the rate limit, so max_torque_jump cannot say more here); the healthy joints change by at
  # most 0.50 Nm per tick (normal: 0.14 Nm).
  lock3_position:
    controller: {mode: position, observer_kind: pi}
    faults: [{kind: lock, joint: 3, start: 3.0}]
    thresholds: {max_position_error: 0.001, max_torque_jump: 25.0}
  # Detected after 40 ms; max |e_p| 0.37 mm; joint 5's command drops by 10.9 Nm at the
  # detection, the healthy joints change by at most 1.0 Nm per tick.
  limp5_position:
    controller: {mode: position, observer_kind: pi}
    faults: [{kind: limp, joint: 5, start: 3.0}]
    thresholds: {max_position_error: 0.001, max_torque_jump: 15.0}
  # Impedance mode with a limp joint: safe hold (failure_reaction: hold). The motors are at rest
  # 42 ms after the detection; the links keep a lightly damped elastic swing (< 0.04 rad/s).
  # The task is abandoned: |p - p_d| grows to 0.13 m as the reference goes on (the evidence).
  # u steps by 14.5 Nm when the hold replaces the law. True energy: -0.0389 J, -0.0346 J with
  # the ports: the torque loop's shaping storage -1/2 dtheta^T (B - B_theta) dtheta ends when the
  # hold replaces the loop (0.0345 J at 3.041 s, the motors' energy the loop had supplied),
  # and the hold's damping takes it out within 7 ms (docs/interpretation.md#named-ports).
  limp5_impedance:
    controller: {mode: impedance, supervisor: {failure_reaction: hold}}
    faults: [{kind: limp, joint: 5, start: 3.0}]
    thresholds: {min_position_error: 0.1, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 max_torque_jump: 15.0, min_true_energy_margin: -0.038}
  # The same with failure_reaction: reconfigure (the default) is NOT safe: the 6-joint law
  # treats the failed joint as fixed, but a limp joint moves; the TCP reaches its goal (2.1 mm
  # at most, 0.3 mm at the end) but the loop is not passive: the tank fills from 2 to its 10 J
  # bound, V1's margin falls to -8.1 J and the torques ring (3.2 Nm RMS above 20 Hz). Shown
  # here as the expected failure (the evidence: V1's margin; docs/results.md#limp-impedance).
  limp5_impedance_reconfigure:
    controller: {mode: impedance}
    faults: [{kind: limp, joint: 5, start: 3.0}]
    thresholds: {expect_unstable: true, max_passivity_margin: -1.0}
  # 50 ms of NaN: bridged (degraded, back to nominal after the window); the run equals the
  # fault-free point_to_point/impedance (0.66 mm, 0.09 Nm per tick).
  nan_tau2_impedance:
    controller: {mode: impedance}
    faults: [{kind: nan, channel: tau, joint: 2, start: 3.0, duration: 0.05}]
    thresholds: {max_position_error: 0.001, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 max_torque_jump: 0.15}
  # 0.5 s without a new navigation sample, not flagged: the held pose stays within the
  # supervisor's 5 mm, so it is used as it is; max |e_p| 1.79 mm, and 4.0 Nm in one tick when
  # fresh samples return.
  navigation_dropout_impedance:
    controller: {mode: impedance}
    faults: [{kind: dropout, channel: navigation, start: 3.0, duration: 0.5}]
    thresholds: {max_position_error: 0.0025, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 max_torque_jump: 5.0}
  # The same dropout flagged stale by the bus: bridged by extrapolating the base pose with its
  # last twist; the run is as without the fault (0.66 mm).
  navigation_dropout_flagged_impedance:
    controller: {mode: impedance}
    faults: [{kind: dropout, channel: navigation, start: 3.0, duration: 0.5, flag: true}]
    thresholds: {max_position_error: 0.001, min_tank_energy: 0.1, min_passivity_margin: -0.05,
                 max_torque_jump: 0.5}
