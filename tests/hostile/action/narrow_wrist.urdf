<?xml version="1.0"?>
<!-- tests/hostile/action: models/irb140.urdf with the wrist (joint 5) limited to +-100 deg (the twin keeps +-115) -->
<!--
  ABB IRB 140 with a parallel-jaw gripper: the kinematic reference for handjog.

  Geometry and limits: /work/shared/facts/robot-irb140.md (ABB product data).
  Base frame z up, x forward; every link frame is aligned with base_link at q = 0
  (upper arm vertical, forearm along +x), joint axes 1:z 2:y 3:y 4:x 5:y 6:x.
  tool0 = flange frame, z out of the flange (= base +x at q = 0).
  tcp   = point between the fingertips, 0.160 m along tool0 z.
  Masses and inertias are plausible estimates (solid boxes / cylinders, ~98 kg
  arm), not ABB data. models/irb140_body.xml must stay identical in kinematics.
-->
<robot name="irb140">

  <material name="abb_grey"><color rgba="0.85 0.85 0.82 1"/></material>
  <material name="dark"><color rgba="0.2 0.2 0.22 1"/></material>

  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <mass value="38.0"/>
      <inertia ixx="0.2872" ixy="0" ixz="0" iyy="0.2872" iyz="0" izz="0.3211"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.13" length="0.2"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.1" rpy="0 0 0"/>
      <geometry><cylinder radius="0.13" length="0.2"/></geometry>
    </collision>
  </link>

  <link name="link_1">
    <inertial>
      <origin xyz="0.02 0 0.28" rpy="0 0 0"/>
      <mass value="22.0"/>
      <inertia ixx="0.179" ixy="0" ixz="0" iyy="0.179" iyz="0" izz="0.2112"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <visual>
      <origin xyz="0.07 0 0.352" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.25" rpy="0 0 0"/>
      <geometry><cylinder radius="0.12" length="0.1"/></geometry>
    </collision>
    <collision>
      <origin xyz="0.07 0 0.352" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.075" length="0.2"/></geometry>
    </collision>
  </link>

  <link name="link_2">
    <inertial>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <mass value="14.0"/>
      <inertia ixx="0.2487" ixy="0" ixz="0" iyy="0.2427" iyz="0" izz="0.0397"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.28"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.18" rpy="0 0 0"/>
      <geometry><box size="0.12 0.1 0.28"/></geometry>
    </collision>
  </link>

  <link name="link_3">
    <inertial>
      <origin xyz="0.06 0 0" rpy="0 0 0"/>
      <mass value="14.0"/>
      <inertia ixx="0.0457" ixy="0" ixz="0" iyy="0.1279" iyz="0" izz="0.1279"/>
    </inertial>
    <visual>
      <origin xyz="0.065 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.25"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0.065 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.055" length="0.25"/></geometry>
    </collision>
  </link>

  <link name="link_4">
    <inertial>
      <origin xyz="0.08 0 0" rpy="0 0 0"/>
      <mass value="6.0"/>
      <inertia ixx="0.006075" ixy="0" ixz="0" iyy="0.01584" iyz="0" izz="0.01584"/>
    </inertial>
    <visual>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0.05 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.04" length="0.16"/></geometry>
    </collision>
  </link>

  <link name="link_5">
    <inertial>
      <origin xyz="0.01 0 0" rpy="0 0 0"/>
      <mass value="3.0"/>
      <inertia ixx="0.00243" ixy="0" ixz="0" iyy="0.00243" iyz="0" izz="0.00243"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
      <material name="abb_grey"/>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.08"/></geometry>
    </collision>
  </link>

  <link name="link_6">
    <inertial>
      <origin xyz="-0.0075 0 0" rpy="0 0 0"/>
      <mass value="0.5"/>
      <inertia ixx="0.000306" ixy="0" ixz="0" iyy="0.000162" iyz="0" izz="0.000162"/>
    </inertial>
    <visual>
      <origin xyz="-0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.015"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="-0.0075 0 0" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.035" length="0.015"/></geometry>
    </collision>
  </link>

  <link name="tool0"/>

  <!-- gripper housing; the two fingers slide along tool0 y (0 = closed, 0.04 = open) -->
  <link name="gripper_base">
    <inertial>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <mass value="0.8"/>
      <inertia ixx="0.001387" ixy="0" ixz="0" iyy="0.000753" iyz="0" izz="0.001287"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.12 0.08"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0 0.04" rpy="0 0 0"/>
      <geometry><box size="0.07 0.12 0.08"/></geometry>
    </collision>
  </link>

  <link name="finger_left">
    <inertial>
      <origin xyz="0 0.009 0.128" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00008" ixy="0" ixz="0" iyy="0.00008" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="0 0.009 0.12875" rpy="0 0 0"/>
      <geometry><box size="0.024 0.01 0.0975"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 0.009 0.12875" rpy="0 0 0"/>
      <geometry><box size="0.024 0.01 0.0975"/></geometry>
    </collision>
  </link>

  <link name="finger_right">
    <inertial>
      <origin xyz="0 -0.009 0.128" rpy="0 0 0"/>
      <mass value="0.1"/>
      <inertia ixx="0.00008" ixy="0" ixz="0" iyy="0.00008" iyz="0" izz="0.00001"/>
    </inertial>
    <visual>
      <origin xyz="0 -0.009 0.12875" rpy="0 0 0"/>
      <geometry><box size="0.024 0.01 0.0975"/></geometry>
      <material name="dark"/>
    </visual>
    <collision>
      <origin xyz="0 -0.009 0.12875" rpy="0 0 0"/>
      <geometry><box size="0.024 0.01 0.0975"/></geometry>
    </collision>
  </link>

  <link name="tcp"/>

  <joint name="joint_1" type="revolute">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="base_link"/>
    <child link="link_1"/>
    <axis xyz="0 0 1"/>
    <!-- +-180 deg, 250 deg/s -->
    <limit lower="-3.141592653589793" upper="3.141592653589793"
           velocity="4.363323129985824" effort="300"/>
  </joint>

  <joint name="joint_2" type="revolute">
    <origin xyz="0.070 0 0.352" rpy="0 0 0"/>
    <parent link="link_1"/>
    <child link="link_2"/>
    <axis xyz="0 1 0"/>
    <!-- -90 .. +110 deg, 250 deg/s -->
    <limit lower="-1.5707963267948966" upper="1.9198621771937625"
           velocity="4.363323129985824" effort="300"/>
  </joint>

  <joint name="joint_3" type="revolute">
    <origin xyz="0 0 0.360" rpy="0 0 0"/>
    <parent link="link_2"/>
    <child link="link_3"/>
    <axis xyz="0 1 0"/>
    <!-- -230 .. +50 deg, 260 deg/s -->
    <limit lower="-4.014257279586958" upper="0.8726646259971648"
           velocity="4.537856055185257" effort="200"/>
  </joint>

  <joint name="joint_4" type="revolute">
    <origin xyz="0.200 0 0" rpy="0 0 0"/>
    <parent link="link_3"/>
    <child link="link_4"/>
    <axis xyz="1 0 0"/>
    <!-- +-200 deg, 360 deg/s -->
    <limit lower="-3.490658503988659" upper="3.490658503988659"
           velocity="6.283185307179586" effort="60"/>
  </joint>

  <joint name="joint_5" type="revolute">
    <origin xyz="0.180 0 0" rpy="0 0 0"/>
    <parent link="link_4"/>
    <child link="link_5"/>
    <axis xyz="0 1 0"/>
    <!-- +-115 deg, 360 deg/s -->
    <limit lower="-1.7453292519943295" upper="1.7453292519943295"
           velocity="6.283185307179586" effort="60"/>
  </joint>

  <joint name="joint_6" type="revolute">
    <origin xyz="0.065 0 0" rpy="0 0 0"/>
    <parent link="link_5"/>
    <child link="link_6"/>
    <axis xyz="1 0 0"/>
    <!-- +-400 deg, 450 deg/s -->
    <limit lower="-6.981317007977318" upper="6.981317007977318"
           velocity="7.853981633974483" effort="30"/>
  </joint>

  <joint name="joint_6-tool0" type="fixed">
    <origin xyz="0 0 0" rpy="0 1.5707963267948966 0"/>
    <parent link="link_6"/>
    <child link="tool0"/>
  </joint>

  <joint name="tool0-gripper_base" type="fixed">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="tool0"/>
    <child link="gripper_base"/>
  </joint>

  <!-- per-finger opening from the centre line, m; the right finger mirrors the left -->
  <joint name="finger_left" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="gripper_base"/>
    <child link="finger_left"/>
    <axis xyz="0 1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="40"/>
  </joint>

  <joint name="finger_right" type="prismatic">
    <origin xyz="0 0 0" rpy="0 0 0"/>
    <parent link="gripper_base"/>
    <child link="finger_right"/>
    <axis xyz="0 -1 0"/>
    <limit lower="0" upper="0.04" velocity="0.1" effort="40"/>
    <mimic joint="finger_left" multiplier="1" offset="0"/>
  </joint>

  <joint name="tool0-tcp" type="fixed">
    <origin xyz="0 0 0.160" rpy="0 0 0"/>
    <parent link="tool0"/>
    <child link="tcp"/>
  </joint>

</robot>
