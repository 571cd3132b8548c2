<?xml version="1.0"?>
<!-- CAESAR-like 7-DOF arm (orbitank default robot, docs/interpretation.md#robot).
     Kinematics, link inertials, position/effort/velocity limits: KUKA LBR iiwa 14, as in
     RobotLocomotion/drake manipulation/models/iiwa_description/urdf/iiwa14_no_collision.urdf
     (efforts/velocities from KUKA's brochure, via drake's README). Visual geometry: URDF
     primitives of the links' size, the satellite bus with solar panels on the mount link and the
     tool on the flange (for the replay page only); no collision geometry.
     Everything URDF cannot hold (elastic drives, friction, base satellite, TCP) is in caesar_like.yaml.
     iiwa_link_0 is the mount; the loader merges it into the satellite bus at the mount pose.
     iiwa_link_flange is a massless frame 0.045 m above link 7 (fixed joint; merged into link 7). -->
<robot name="caesar_like">
  <!-- visual materials (the replay page; no effect on the dynamics) -->
  <material name="arm_white"><color rgba="0.92 0.92 0.90 1"/></material>
  <material name="arm_orange"><color rgba="0.95 0.45 0.10 1"/></material>
  <material name="arm_grey"><color rgba="0.45 0.47 0.50 1"/></material>
  <material name="tool_dark"><color rgba="0.20 0.20 0.22 1"/></material>
  <material name="tcp_red"><color rgba="0.85 0.10 0.10 1"/></material>
  <material name="bus_foil"><color rgba="0.85 0.68 0.25 1"/></material>
  <material name="structure"><color rgba="0.60 0.60 0.62 1"/></material>
  <material name="solar_cell"><color rgba="0.10 0.18 0.45 1"/></material>
  <link name="iiwa_link_0">
    <!-- satellite bus (visual only: its mass is in caesar_like.yaml), centred at the base frame,
         i.e. -mount in this frame; the mount sits on the top face near the +x edge -->
    <visual>
      <origin xyz="-0.6 0 -0.8" rpy="0 0 0"/>
      <geometry><box size="1.4 1.4 1.6"/></geometry>
      <material name="bus_foil"/>
    </visual>
    <!-- solar panel wings along +-y (yoke + panel), below the arm -->
    <visual>
      <origin xyz="-0.6 0.825 -0.8" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.25"/></geometry>
      <material name="structure"/>
    </visual>
    <visual>
      <origin xyz="-0.6 2.25 -0.8" rpy="0 0 0"/>
      <geometry><box size="0.03 2.6 1.2"/></geometry>
      <material name="solar_cell"/>
    </visual>
    <visual>
      <origin xyz="-0.6 -0.825 -0.8" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.03" length="0.25"/></geometry>
      <material name="structure"/>
    </visual>
    <visual>
      <origin xyz="-0.6 -2.25 -0.8" rpy="0 0 0"/>
      <geometry><box size="0.03 2.6 1.2"/></geometry>
      <material name="solar_cell"/>
    </visual>
    <!-- arm mount -->
    <visual>
      <origin xyz="0 0 0.07875" rpy="0 0 0"/>
      <geometry><cylinder radius="0.11" length="0.1575"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <inertial>
      <origin xyz="-0.1 0 0.07" rpy="0 0 0"/>
      <mass value="5.0"/>
      <inertia ixx="0.05" ixy="0" ixz="0" iyy="0.06" iyz="0" izz="0.03"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_1" type="revolute">
    <parent link="iiwa_link_0"/>
    <child link="iiwa_link_1"/>
    <origin xyz="0 0 0.1575" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="320" velocity="1.48353"/>
  </joint>
  <link name="iiwa_link_1">
    <visual>
      <origin xyz="0 0 0.10125" rpy="0 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2025"/></geometry>
      <material name="arm_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2025" rpy="0 0 0"/>
      <geometry><sphere radius="0.075"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <inertial>
      <origin xyz="0 -0.03 0.12" rpy="0 0 0"/>
      <mass value="5.76"/>
      <inertia ixx="0.033" ixy="0" ixz="0" iyy="0.0333" iyz="0" izz="0.0123"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_2" type="revolute">
    <parent link="iiwa_link_1"/>
    <child link="iiwa_link_2"/>
    <origin xyz="0 0 0.2025" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="320" velocity="1.48353"/>
  </joint>
  <link name="iiwa_link_2">
    <visual>
      <origin xyz="0 0.10225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.07" length="0.2045"/></geometry>
      <material name="arm_white"/>
    </visual>
    <inertial>
      <origin xyz="0.0003 0.059 0.042" rpy="0 0 0"/>
      <mass value="6.35"/>
      <inertia ixx="0.0305" ixy="0" ixz="0" iyy="0.0304" iyz="0" izz="0.011"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_3" type="revolute">
    <parent link="iiwa_link_2"/>
    <child link="iiwa_link_3"/>
    <origin xyz="0 0.2045 0" rpy="1.5707963267948966 0 3.141592653589793"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="176" velocity="1.74533"/>
  </joint>
  <link name="iiwa_link_3">
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.065" length="0.2155"/></geometry>
      <material name="arm_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.07"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <inertial>
      <origin xyz="0 0.03 0.13" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.025" ixy="0" ixz="0" iyy="0.0238" iyz="0" izz="0.0076"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_4" type="revolute">
    <parent link="iiwa_link_3"/>
    <child link="iiwa_link_4"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="176" velocity="1.309"/>
  </joint>
  <link name="iiwa_link_4">
    <visual>
      <origin xyz="0 0.09225 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.065" length="0.1845"/></geometry>
      <material name="arm_white"/>
    </visual>
    <inertial>
      <origin xyz="0 0.067 0.034" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.017" ixy="0" ixz="0" iyy="0.0164" iyz="0" izz="0.006"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_5" type="revolute">
    <parent link="iiwa_link_4"/>
    <child link="iiwa_link_5"/>
    <origin xyz="0 0.1845 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.96706" upper="2.96706" effort="110" velocity="2.26893"/>
  </joint>
  <link name="iiwa_link_5">
    <visual>
      <origin xyz="0 0 0.10775" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.2155"/></geometry>
      <material name="arm_white"/>
    </visual>
    <visual>
      <origin xyz="0 0 0.2155" rpy="0 0 0"/>
      <geometry><sphere radius="0.065"/></geometry>
      <material name="arm_orange"/>
    </visual>
    <inertial>
      <origin xyz="0.0001 0.021 0.076" rpy="0 0 0"/>
      <mass value="3.5"/>
      <inertia ixx="0.01" ixy="0" ixz="0" iyy="0.0087" iyz="0" izz="0.00449"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_6" type="revolute">
    <parent link="iiwa_link_5"/>
    <child link="iiwa_link_6"/>
    <origin xyz="0 0 0.2155" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-2.0944" upper="2.0944" effort="40" velocity="2.35619"/>
  </joint>
  <link name="iiwa_link_6">
    <visual>
      <origin xyz="0 0.0405 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.06" length="0.081"/></geometry>
      <material name="arm_white"/>
    </visual>
    <inertial>
      <origin xyz="0 0.0006 0.0004" rpy="0 0 0"/>
      <mass value="1.8"/>
      <inertia ixx="0.0049" ixy="0" ixz="0" iyy="0.0047" iyz="0" izz="0.0036"/>
    </inertial>
  </link>
  <joint name="iiwa_joint_7" type="revolute">
    <parent link="iiwa_link_6"/>
    <child link="iiwa_link_7"/>
    <origin xyz="0 0.081 0" rpy="-1.5707963267948966 3.141592653589793 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.05433" upper="3.05433" effort="40" velocity="2.35619"/>
  </joint>
  <link name="iiwa_link_7">
    <visual>
      <origin xyz="0 0 0.0225" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.045"/></geometry>
      <material name="arm_grey"/>
    </visual>
    <inertial>
      <origin xyz="0 0 0.02" rpy="0 0 0"/>
      <mass value="1.2"/>
      <inertia ixx="0.001" ixy="0" ixz="0" iyy="0.001" iyz="0" izz="0.001"/>
    </inertial>
  </link>
  <link name="iiwa_link_flange">
    <!-- tool: a plate on the flange and a tip at the TCP (the flange origin) -->
    <visual>
      <origin xyz="0 0 -0.006" rpy="0 0 0"/>
      <geometry><cylinder radius="0.04" length="0.012"/></geometry>
      <material name="tool_dark"/>
    </visual>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><sphere radius="0.015"/></geometry>
      <material name="tcp_red"/>
    </visual>
  </link>
  <joint name="iiwa_joint_flange" type="fixed">
    <parent link="iiwa_link_7"/>
    <child link="iiwa_link_flange"/>
    <origin xyz="0 0 0.045" rpy="0 0 0"/>
  </joint>
</robot>
