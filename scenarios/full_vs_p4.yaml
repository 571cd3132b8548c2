# The full floating-base law (27) (generalized Jacobian, M_sigma, Lambda_sigma, null space (23))
# against the simplified law (36) under assumption P.4 (base treated as fixed), on the
# point-to-point task of Figs. 4/5: base motion and TCP error side by side.
name: full_vs_p4
description: "point-to-point task with law (27) (full floating base) vs law (36) (P.4)"
extends: point_to_point
variants:
  p4_law36:
    thresholds: {}  # true energy -0.0054 J, -0.0012 J with the named ports
    controller: {mode: impedance, law: p4}
  full_law27:
    controller: {mode: impedance, law: full}
  p4_attitude_control:
    description: "law (36) with the satellite holding its attitude (P.4 'compensated by satellite')"
    controller: {mode: impedance, law: p4}
    plant: {base_attitude_control: {enabled: true}}
thresholds:
  max_position_error: 0.01
  min_tank_energy: 0.1
  min_passivity_margin: -0.05
