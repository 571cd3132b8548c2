# Mass-ratio study: the 5 cm step of Fig. 3 on servicers of 40, 100, 300 and 800 kg (the base
# body: bus + arm mount; its inertia scales with the mass), free floating (no attitude control),
# with the full floating-base law (27) and the P.4 law (36). On the 800 kg base (mass ratio 31:1
# to the 26 kg arm) the two cannot be told apart; the lighter the base, the more the recoiling
# base takes TCP motion away, which (27) models (generalized Jacobian, reduced inertia) and (36)
# neglects. The singularity floor is relative to the robot's own scale at its home pose
# (docs/controllers.md, "Singularities"): an absolute floor of 1e-2 1/kg stalled (27) 9 mm short
# on the 40 kg base. Results: docs/results.md, "Mass ratio".
name: mass_ratio
description: "5 cm step on a 40/100/300/800 kg free-floating base, law (27) vs (36)"
extends: step_response
figure: ""
duration: 3.0
thresholds:
  max_settling_time: 2.5    # 2 % band
  max_overshoot: 0.10
  max_singular_ticks: 0
# True-energy limits from the measured margins (docs/results.md, "true-energy"); law (36)'s
# residual is the base reaction that P.4 neglects (a named port, shown in the report).
variants:
  law27_40kg:
    model: {base_mass: 40}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.021}  # measured -0.018 J
  law36_40kg:
    model: {base_mass: 40}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.25}  # measured -0.227 J
  law27_100kg:
    model: {base_mass: 100}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.0095}  # measured -0.0084 J
  law36_100kg:
    model: {base_mass: 100}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.145}  # measured -0.129 J
  law27_300kg:
    model: {base_mass: 300}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.0085}  # measured -0.0076 J
  law36_300kg:
    model: {base_mass: 300}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.057}  # measured -0.051 J
  law27_800kg:
    model: {base_mass: 800}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.0085}  # measured -0.0073 J
  law36_800kg:
    model: {base_mass: 800}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.021}  # measured -0.019 J
