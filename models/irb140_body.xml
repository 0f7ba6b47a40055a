<!--
  The IRB 140 body tree with the parallel-jaw gripper. Included inside <worldbody>
  by irb140.xml and lab_cell.xml, so both hold the same robot.

  Kinematics are identical to models/irb140.urdf (same numbers, same joint names,
  axes and ranges in rad); change both together. Frames: z up, x forward, every
  link frame aligned with base_link at q = 0. Sites: tool0 = flange frame (z out of
  the flange), tcp = between the fingertips, 0.160 m along tool0 z, same orientation.
-->
<mujoco>
  <body name="base_link" childclass="irb140">
    <inertial pos="0 0 0.1" mass="38.0" diaginertia="0.2872 0.2872 0.3211"/>
    <geom name="base_link" type="cylinder" pos="0 0 0.1" size="0.13 0.1"/>

    <body name="link_1" pos="0 0 0">
      <inertial pos="0.02 0 0.28" mass="22.0" diaginertia="0.179 0.179 0.2112"/>
      <joint name="joint_1" class="irb140_axis" axis="0 0 1"
             range="-3.141592653589793 3.141592653589793"/>
      <geom name="link_1" type="cylinder" pos="0 0 0.25" size="0.12 0.05"/>
      <geom name="link_1_shoulder" type="cylinder" fromto="0.07 -0.1 0.352 0.07 0.1 0.352"
            size="0.075"/>

      <body name="link_2" pos="0.070 0 0.352">
        <inertial pos="0 0 0.18" mass="14.0" diaginertia="0.2487 0.2427 0.0397"/>
        <joint name="joint_2" class="irb140_axis" axis="0 1 0"
               range="-1.5707963267948966 1.9198621771937625"/>
        <geom name="link_2" type="box" pos="0 0 0.18" size="0.06 0.05 0.14"/>

        <body name="link_3" pos="0 0 0.360">
          <inertial pos="0.06 0 0" mass="14.0" diaginertia="0.0457 0.1279 0.1279"/>
          <joint name="joint_3" class="irb140_axis" axis="0 1 0"
                 range="-4.014257279586958 0.8726646259971648"/>
          <geom name="link_3" type="capsule" fromto="-0.06 0 0 0.19 0 0" size="0.055"/>

          <body name="link_4" pos="0.200 0 0">
            <inertial pos="0.08 0 0" mass="6.0" diaginertia="0.006075 0.01584 0.01584"/>
            <joint name="joint_4" class="irb140_wrist" axis="1 0 0"
                   range="-3.490658503988659 3.490658503988659"/>
            <geom name="link_4" type="capsule" fromto="0.01 0 0 0.09 0 0" size="0.04"/>

            <body name="link_5" pos="0.180 0 0">
              <inertial pos="0.01 0 0" mass="3.0" diaginertia="0.00243 0.00243 0.00243"/>
              <joint name="joint_5" class="irb140_wrist" axis="0 1 0"
                     range="-2.007128639793479 2.007128639793479"/>
              <geom name="link_5" type="cylinder" fromto="0 -0.04 0 0 0.04 0" size="0.04"/>
              <!-- the wrist centre (axes 4, 5, 6 meet here): a point for monitors -->
              <site name="wrist_centre" pos="0 0 0"/>

              <body name="link_6" pos="0.065 0 0">
                <inertial pos="-0.0075 0 0" mass="0.5" diaginertia="0.000306 0.000162 0.000162"/>
                <joint name="joint_6" class="irb140_wrist" axis="1 0 0"
                       range="-6.981317007977318 6.981317007977318"/>
                <geom name="link_6" type="cylinder" fromto="-0.015 0 0 0 0 0" size="0.035"
                      rgba="0.2 0.2 0.22 1"/>
                <!-- quat of rpy (0, pi/2, 0): tool0 z = link_6 x -->
                <site name="tool0" pos="0 0 0" quat="0.7071067811865476 0 0.7071067811865476 0"/>

                <!-- gripper frame = tool0; fingers slide along its y axis -->
                <body name="gripper" childclass="gripper" pos="0 0 0"
                      quat="0.7071067811865476 0 0.7071067811865476 0">
                  <inertial pos="0 0 0.04" mass="0.8" diaginertia="0.001387 0.000753 0.001287"/>
                  <geom name="gripper" type="box" pos="0 0 0.04" size="0.035 0.06 0.04"/>
                  <site name="tcp" pos="0 0 0.160"/>

                  <!-- per-finger opening from the centre line: 0 closed, 0.04 m open -->
                  <body name="finger_left" pos="0 0 0">
                    <inertial pos="0 0.009 0.128" mass="0.1" diaginertia="0.00008 0.00008 0.00001"/>
                    <joint name="finger_left" class="gripper_finger" axis="0 1 0"/>
                    <geom name="finger_left" type="box" pos="0 0.009 0.12875"
                          size="0.012 0.005 0.04875"/>
                    <geom name="pad_left" class="gripper_pad" type="box" pos="0 0.002 0.16"
                          size="0.012 0.002 0.0175"/>
                  </body>
                  <body name="finger_right" pos="0 0 0">
                    <inertial pos="0 -0.009 0.128" mass="0.1" diaginertia="0.00008 0.00008 0.00001"/>
                    <joint name="finger_right" class="gripper_finger" axis="0 -1 0"/>
                    <geom name="finger_right" type="box" pos="0 -0.009 0.12875"
                          size="0.012 0.005 0.04875"/>
                    <geom name="pad_right" class="gripper_pad" type="box" pos="0 -0.002 0.16"
                          size="0.012 0.002 0.0175"/>
                  </body>
                </body>
              </body>
            </body>
          </body>
        </body>
      </body>
    </body>
  </body>
</mujoco>
