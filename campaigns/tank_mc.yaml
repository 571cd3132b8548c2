# The tank's worth as a statistic: random load-carrying tasks, some of them ending in contact,
# each run once with the tank and once without (grid). The arm carries a load of 10-35 N (on the
# TCP, along +y, ramped on and off) 0.15-0.25 m sideways and back; a compliant wall 0.2-0.35 m
# away (stiffness 1-20 kN/m) stops the longer moves. The nominal-mode K_c(q) pumps energy into
# such cycles (docs/controllers.md, "The tank's worth"); the rate `violation` counts the runs
# whose worst-interval margin of the controller's energy goes below -15 mJ (the tolerance of
# the tank_worth scenario), and its mean size.
name: tank_mc
description: "random load-carrying and contact tasks, with and without the tank: passivity violations each way"
base: tank_worth
runs: 60
seed: 2027
grid:
  variant: [tank, no_tank]
parameters:
  $load: {uniform: [10.0, 35.0]}       # [N]
  $dy: {uniform: [0.15, 0.25]}         # [m]
  $wall: {uniform: [0.2, 0.35]}        # [m]
  $k: {log_uniform: [1000.0, 20000.0]} # [N/m]
set:
  duration: 7.5
  thresholds.max_position_error: 0.15
  trajectory.waypoints: "[{position: [0.0, ${dy}, 0.0], duration: 2.5, hold: 0.8}, {position: [0.0, 0.0, 0.0], duration: 2.5, hold: 0.5}]"
  wrenches: "[{profile: ramp, start: 0.2, duration: 0.5, wrench: [0.0, ${load}, 0.0, 0.0, 0.0, 0.0]}, {profile: ramp, start: 4.3, duration: 0.5, wrench: [0.0, -${load}, 0.0, 0.0, 0.0, 0.0]}]"
  contacts: "[{kind: wall, offset: [0.0, ${wall}, 0.0], normal: [0.0, -1.0, 0.0], stiffness: ${k}, damping: 30.0, friction: 0.1}]"
group_by: [variant]
worst: {count: 3, metrics: [interval_margin, max_contact_force, max_position_error]}
keep_series: worst
rates:
  - {name: violation, metric: interval_margin, below: -0.015}
