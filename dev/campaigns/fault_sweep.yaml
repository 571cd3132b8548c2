# Every fault kind at mid-path of point_to_point, both modes (issue 12): a reduced sweep.
name: fault_sweep
description: "every fault kind on every channel it applies to, at mid-path of point_to_point, impedance and position mode"
base: point_to_point
runs: 1
seed: 2028
grid:
  variant: [impedance, position]
  $fault:
    - "[{kind: nan, channel: tau, joint: 2, start: 3.0, duration: 0.05}]"
    - "[{kind: nan, channel: theta, joint: 4, start: 3.0, duration: 0.05}]"
    - "[{kind: nan, channel: navigation, start: 3.0, duration: 0.05}]"
    - "[{kind: dropout, channel: dtheta, joint: 3, start: 3.0, duration: 0.05, flag: true}]"
    - "[{kind: dropout, channel: tau, joint: 5, start: 3.0, duration: 0.05}]"
    - "[{kind: dropout, channel: navigation, start: 3.0, duration: 0.5}]"
    - "[{kind: stuck, channel: theta, joint: 2, start: 3.0, duration: 0.5}]"
    - "[{kind: bias, channel: tau, joint: 6, start: 3.0, magnitude: 5.0}]"
    - "[{kind: bias, channel: navigation, component: 1, start: 3.0, magnitude: 0.002}]"
    - "[{kind: spikes, channel: tau, joint: 1, start: 3.0, duration: 1.0, magnitude: 20.0, probability: 0.05}]"
    - "[{kind: noise, channel: dtheta, joint: 0, start: 3.0, duration: 0.5, magnitude: 0.05}]"
    - "[{kind: delay, channel: theta, joint: 7, start: 3.0, duration: 1.0, delay_ticks: 40}]"
    - "[{kind: intermittent, channel: tau, joint: 3, start: 3.0, duration: 1.0, probability: 0.2, flag: true}]"
    - "[{kind: saturation, channel: dtau, joint: 2, start: 3.0, magnitude: 1.0}]"
    - "[{kind: nan, channel: wrench, start: 3.0, duration: 0.05}]"
    - "[{kind: saturation, channel: wrench, component: 3, start: 3.0, magnitude: 0.01}]"
    - "[{kind: lock, joint: 3, start: 3.0}]"
    - "[{kind: lock, joint: 6, start: 3.0}]"
    - "[{kind: limp, joint: 5, start: 3.0}]"
    - "[{kind: limp, joint: 2, start: 3.0}]"
    - "[{kind: torque_limit, joint: 4, start: 3.0, magnitude: 5.0}]"
    - "[{kind: torque_scale, joint: 2, start: 3.0, magnitude: 0.5}]"
    - "[{kind: lock, joint: 3, start: 3.0}, {kind: nan, channel: tau, joint: 2, start: 3.2, duration: 0.05}]"
set:
  faults: "${fault}"
group_by: [variant]
worst: {count: 3, metrics: [max_position_error, max_torque_jump]}
keep_series: none
