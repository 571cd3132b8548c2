# Measurement delay sweep: the point-to-point task of Figs. 4/5 with 0-8 control ticks
# (0-2 ms) of delay on every measurement, in both modes. The torque loops' analytic margins
# (docs/controllers.md, "Delay margins") put the end between 4 and 5 ticks (joints 5/6,
# about 4.6); the runs up to 4 ticks must meet the accuracy targets, the runs beyond it must
# show the instability plainly (the oscillating arm throws the base beyond 0.6 deg; a stable
# run turns it 0.47 deg): they are marked expect_unstable, so their verdict reads
# "UNSTABLE (expected)", and one that stayed stable would fail.
name: delay_sweep
description: "point-to-point task with 0-8 ticks of measurement delay, impedance and position mode"
extends: point_to_point
# The sweep measures the control law's own delay margin: the fault supervisor, which would
# bridge the oscillating readings and hold the diverging arm, is off (docs/controllers.md#supervisor).
controller: {supervisor: {enabled: false}}
variants:
  impedance_0:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 0}}
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  impedance_1:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 1}}
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  impedance_2:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 2}}
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  impedance_3:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 3}}
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  impedance_4:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 4}}
    thresholds: {max_position_error: 0.002, min_tank_energy: 0.1, min_passivity_margin: -0.05}
  impedance_5:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 5}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  impedance_6:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 6}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  impedance_7:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 7}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  impedance_8:
    controller: {mode: impedance, observer_kind: p}
    plant: {sensors: {delay_ticks: 8}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  position_0:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 0}}
    thresholds: {max_position_error: 0.002}
  position_1:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 1}}
    thresholds: {max_position_error: 0.002}
  position_2:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 2}}
    thresholds: {max_position_error: 0.002}
  position_3:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 3}}
    thresholds: {max_position_error: 0.002}
  position_4:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 4}}
    thresholds: {max_position_error: 0.002}
  position_5:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 5}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  position_6:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 6}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  position_7:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 7}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
  position_8:
    controller: {mode: position, observer_kind: pi}
    plant: {sensors: {delay_ticks: 8}}
    thresholds: {expect_unstable: true, min_base_attitude_drift: 0.0105}  # beyond the margin
