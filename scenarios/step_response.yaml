# Paper Fig. 3: step response of the Cartesian impedance controller (Table 2: 800 N/m, 200 Nm/rad,
# D_xi = 0.7) in the multi-rate setup of Sec. 5: control 4 kHz, model terms at 4/3 kHz.
name: step_response
description: "5 cm step of the desired TCP position along x, impedance mode with tank, law (36)"
figure: "Fig. 3"
duration: 3.0
trajectory:
  kind: step
  start: 0.2
  position: [0.05, 0.0, 0.0]
controller:
  mode: impedance
  rate_hz: 4000
  model_divider: 3
thresholds:
  max_overshoot: 0.15
  max_settling_time: 2.0
  min_tank_energy: 0.1
  min_passivity_margin: -0.01
