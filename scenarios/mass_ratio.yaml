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
# Limits on the true-energy margin with the named ports (docs/results.md, "true-energy"),
# measured + ~10 %: law (36)'s base reaction that P.4 neglects is a named port (true energy
# -0.227 J on 40 kg); what remains is not explained by a port (law (27): the same in V1).
variants:
  law27_40kg:
    model: {base_mass: 40}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.021}  # with ports -0.0185 J (true -0.018)
  law36_40kg:
    model: {base_mass: 40}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.079}  # with ports -0.0717 J (true -0.227)
  law27_100kg:
    model: {base_mass: 100}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.0095}  # with ports -0.0083 J (true -0.0084)
  law36_100kg:
    model: {base_mass: 100}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.045}  # with ports -0.0405 J (true -0.129)
  law27_300kg:
    model: {base_mass: 300}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.0075}  # with ports -0.0065 J (true -0.0076)
  law36_300kg:
    model: {base_mass: 300}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.0155}  # with ports -0.0139 J (true -0.051)
  law27_800kg:
    model: {base_mass: 800}
    controller: {law: full}
    thresholds: {min_true_energy_margin: -0.007}  # with ports -0.0060 J (true -0.0073)
  law36_800kg:
    model: {base_mass: 800}
    controller: {law: p4}
    thresholds: {min_true_energy_margin: -0.0092}  # with ports -0.0082 J (true -0.019)
