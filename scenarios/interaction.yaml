# Interaction: approach and push a compliant wall (fixed in space) and a free-floating target
# (a 20 kg sphere), pressing 2 cm beyond the surface, then slide along the wall and retract.
# The stiffness K_c(q) varies with the configuration (nominal mode, D3); with the tank its
# variation is paid from the tank (passive), without it K_c(q) is applied directly.
# In orbit the contact force also pushes the whole servicer away: keep the push short and soft.
name: interaction
description: "push a compliant wall / a floating target 2 cm deep, slide, retract; tank vs no tank"
duration: 6.0
trajectory:
  kind: waypoints
  start: 0.3
  waypoints:
    - {position: [0.0, 0.0, -0.05], duration: 1.5, hold: 0.3}   # 3 cm to the surface + 2 cm in
    - {position: [0.0, 0.08, -0.05], duration: 1.5, hold: 0.2}  # slide
    - {position: [0.0, 0.08, 0.0], duration: 1.2}               # retract
controller:
  observer_kind: p
contacts:
  - {kind: wall, offset: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0], stiffness: 3000, damping: 30,
     friction: 0.1}
thresholds:
  min_contact_force: 5.0      # contact really happened
  max_contact_force: 40.0
variants:
  wall_tank:
    thresholds: {min_tank_energy: 0.1, min_passivity_margin: -0.05}
  wall_no_tank:
    controller: {tank: {enabled: false}}
  target_tank:
    contacts:
      - {kind: floating_target, offset: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0], stiffness: 3000,
         damping: 30, target_mass: 20, target_inertia: 0.5, target_radius: 0.2}
    thresholds: {min_tank_energy: 0.1, min_passivity_margin: -0.05, min_contact_force: 1.0}
  target_no_tank:
    controller: {tank: {enabled: false}}
    contacts:
      - {kind: floating_target, offset: [0.0, 0.0, -0.03], normal: [0.0, 0.0, 1.0], stiffness: 3000,
         damping: 30, target_mass: 20, target_inertia: 0.5, target_radius: 0.2}
    thresholds: {min_contact_force: 1.0}
