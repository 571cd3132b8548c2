# CAESAR-like robot: sidecar of caesar_like.urdf (schema: docs/robot_files.md; where the values
# come from: docs/interpretation.md#robot).
# Units: SI, link side (motor quantities reflected through the gear), angles in rad.
# All drive values are estimates, consistent with the paper's Table 1 (interpretation.md#table-1).
name: caesar_like

base:
  type: floating               # the 800 kg free-floating servicer satellite, no gravity in orbit
  name: satellite_bus
  mass: 800.0                  # [kg] bus alone; the arm's mount (iiwa_link_0, 5 kg) is added
  com: [0.0, 0.0, 0.0]         # [m] bus COM in the base frame
  inertia: [350.0, 400.0, 300.0]  # [kg m^2] about the bus COM, base axes (diagonal)
  mount:                       # pose of the arm root link iiwa_link_0 in the base frame
    xyz: [0.6, 0.0, 0.8]
    rpy: [0.0, 0.0, 0.0]
  gravity: [0.0, 0.0, 0.0]     # orbit; LoadBuiltinRobot(BaseType::kFixed) gives the ground test

joints:
  # Order of every per-joint list below (a single number applies to all joints).
  names: [iiwa_joint_1, iiwa_joint_2, iiwa_joint_3, iiwa_joint_4, iiwa_joint_5, iiwa_joint_6,
          iiwa_joint_7]
  gear_ratio: 160                                             # Harmonic Drive N
  stiffness: [3.0e4, 3.0e4, 2.0e4, 2.0e4, 1.0e4, 1.0e4, 1.0e4]  # K [Nm/rad], eq. (3)
  motor_inertia: [2.0, 2.0, 1.0, 1.0, 0.4, 0.4, 0.4]          # B = N^2 J_m [kg m^2], eq. (1)
  joint_damping: 0.0                                          # D_j [Nm s/rad]
  max_motor_torque: [320, 320, 176, 176, 110, 40, 40]         # |u| [Nm] = iiwa link torque limits
  max_torque_rate: 1.0e5                                      # |du/dt| [Nm/s] (not limiting at 4 kHz)
  soft_velocity_limit: 0.3490658503988659                     # 20 deg/s, for trajectories
  friction:                                                   # tau_f of eq. (1), motor side
    kind: stribeck
    coulomb: [10.0, 10.0, 6.0, 6.0, 3.0, 3.0, 3.0]            # tau_c [Nm]
    stiction: [12.5, 12.5, 7.5, 7.5, 3.75, 3.75, 3.75]        # tau_s [Nm]
    viscous: [12.0, 12.0, 8.0, 8.0, 4.0, 4.0, 4.0]            # d_v [Nm s/rad]
    stribeck_velocity: 0.02                                   # v_s [rad/s]
    lugre_sigma0: 1.0e5                                       # [Nm/rad] (kind: lugre only)
    lugre_sigma1: 300.0                                       # [Nm s/rad] (kind: lugre only)

tcp:                           # tool centre point: on the flange (no tool mounted)
  name: tcp
  link: iiwa_link_flange
  xyz: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]

ft_sensor:                     # wrist force/torque sensor, at the flange
  name: ft_sensor
  link: iiwa_link_flange
  xyz: [0.0, 0.0, 0.0]
  rpy: [0.0, 0.0, 0.0]

# Home pose (0, 30, 0, -60, 0, 60, 0) deg: elbow bent, wrist bent, away from singularities.
q_home: [0.0, 0.5235987755982988, 0.0, -1.0471975511965976, 0.0, 1.0471975511965976, 0.0]
