# The tank's worth as a statistic: random load-carrying tasks, some of them ending in contact,
# each task with and without the tank (grid, the same samples at every grid point). As in the
# tank_worth scenario, the arm carries a load (10-35 N along tank_worth's direction, on the TCP
# with its reaction on the bus, ramped on before the move and off after it) 0.15-0.3 m sideways
# and back. In the contact tasks a compliant wall (1-20 kN/m) stands at 92 % of the way, so the
# arm presses into it by 8 % of the distance; in the free ones it stands beyond (150 %). The nominal-mode K_c(q) pumps energy into
# such cycles (docs/controllers.md, "The tank's worth"); the rate `violation` counts the runs
# whose worst-interval margin of the controller's energy goes below -15 mJ (the tolerance of
# the tank_worth scenario), and its mean size.
name: tank_mc
description: "random load-carrying and contact tasks, with and without the tank: passivity violations each way"
base: tank_worth
runs: 50
seed: 2027
grid:
  variant: [tank, no_tank]
  $reach: [0.92, 1.5]                  # wall at this fraction of the distance
parameters:
  $load: {uniform: [10.0, 35.0]}       # [N]
  $dy: {uniform: [0.15, 0.3]}          # [m]
  $k: {log_uniform: [1000.0, 20000.0]} # [N/m]
set:
  duration: 7.5
  thresholds.max_position_error: 0.15
  trajectory.waypoints: "[{position: [0.0, ${dy}, 0.0], duration: 2.5, hold: 0.8}, {position: [0.0, 0.0, 0.0], duration: 2.5, hold: 0.5}]"
  # Per newton of load: the TCP force [0.6672, 0.6868, 0.2888] and on the bus the opposite force
  # with the pair's moment [0.9284, -0.576, -0.7744] (tank_worth's wrenches / 25 N).
  plant.wrenches: "[{kind: ramp, start: 0.2, duration: 0.5, wrench: [${load*0.6672}, ${load*0.6868}, ${load*0.2888}, 0, 0, 0]},
    {kind: ramp, start: 4.3, duration: 0.5, wrench: [${load*-0.6672}, ${load*-0.6868}, ${load*-0.2888}, 0, 0, 0]},
    {kind: ramp, start: 0.2, duration: 0.5, frame: satellite_bus, wrench: [${load*-0.6672}, ${load*-0.6868}, ${load*-0.2888}, ${load*0.9284}, ${load*-0.576}, ${load*-0.7744}]},
    {kind: ramp, start: 4.3, duration: 0.5, frame: satellite_bus, wrench: [${load*0.6672}, ${load*0.6868}, ${load*0.2888}, ${load*-0.9284}, ${load*0.576}, ${load*0.7744}]}]"
  plant.walls: "[{anchor: frame_start, point: [0.0, ${dy*reach}, 0.0], normal: [0.0, -1.0, 0.0], stiffness: ${k}, damping: 30.0, friction: 0.1}]"
group_by: [variant, $reach]
worst: {count: 3, metrics: [interval_margin, true_energy_with_ports, max_position_error]}
keep_series: worst
rates:
  - {name: violation, metric: interval_margin, below: -0.015}
