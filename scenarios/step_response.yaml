# Paper Fig. 3: step response of the Cartesian impedance controller, Table 2 gains (800 N/m,
# 200 Nm/rad, D_xi = 0.7), in the multi-rate setup of Sec. 5 (control 4 kHz, model terms 4/3 kHz).
# A 2nd-order mode with zeta = 0.7 overshoots by exp(-pi zeta / sqrt(1 - zeta^2)) = 4.6 %.
name: step_response
description: "5 cm step of the desired TCP position along x; impedance mode, tank, law (36)"
figure: "Fig. 3"
duration: 3.0
trajectory:
  kind: step
  start: 0.2
  position: [0.05, 0.0, 0.0]
controller:
  mode: impedance
  rate_hz: 4000
  model_divider: 3          # model terms at 4/3 kHz (Sec. 5)
  # P-type friction observer: the PI type keeps an integrator on the motor position error that
  # hunts against stick-slip friction in impedance mode (see variant pi_observer).
  observer_kind: p
thresholds:
  min_overshoot: 0.01       # zeta = 0.7 design: 4.6 % for one mode; a clearly damped, not
  max_overshoot: 0.10       # overdamped response
  max_settling_time: 1.5    # 2 % band, about 4 / (zeta omega_n) with omega_n ~ 4-6 rad/s
  min_tank_energy: 0.1      # epsilon
  min_passivity_margin: -0.05
  # true energy -0.0187 J, with the named ports (torque loop, base reaction, null space)
  # -0.0082 J over [0.43, 0.90] s: not explained by a port (V1 -0.0148 J, docs/results.md)
  min_true_energy_margin: -0.0092
variants:
  multi_rate: {}
  all_4khz:
    controller: {model_divider: 1}
  # Table 1 exactly as printed: joint 4's K_S = 0.0016764 s (torque-loop zeta 0.06; the
  # default reads the dropped digit back, 0.016764) and joint 7 with its torque loop (the default
  # turns it off: delay margin 1.3 ticks). docs/interpretation.md, "Delay".
  table1_printed:
    controller:
      k_t: [1.590, 4.966, 4.461, 2.495, 2.709, 1.940, 1.521]
      k_s: [0.0068798, 0.0182072, 0.0083539, 0.0016764, 0.0221534, 0.0060800, 0.0053030]
    thresholds: {min_true_energy_margin: -0.0092}  # with the ports -0.0082 J (true -0.022)
  # Shows a failure mode, so only the tank bound is checked: the PI observer's integrator and the
  # stick-slip friction form a limit cycle (+-4 mm, ~1.5 s period); the response never settles
  # and the passivity margin of (39) drifts negative (energy injected by the hunting loop).
  pi_observer:
    description: "as multi_rate, with the PI-type friction observer: limit cycle with stick-slip friction"
    controller: {observer_kind: pi}
    thresholds: {max_settling_time: ~, min_overshoot: ~, max_overshoot: ~, min_passivity_margin: ~,
                 min_true_energy_margin: -0.0105}  # ports: -0.0094 J (hunting observer)
