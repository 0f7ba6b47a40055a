<!--
  Actuators, gripper coupling and contact exclusions of the IRB 140 + gripper.
  Included at the top level (after the body tree) by irb140.xml and lab_cell.xml.

  motor_1..motor_6 are raw joint torques (N m, gear 1) clamped to the drive limits;
  the position drive law runs in C++ in the sim backend, not here.
  gripper is a position servo on finger_left (target opening per finger, m,
  0 closed .. 0.04 open); finger_right follows through the equality constraint.
-->
<mujoco>
  <contact>
    <!-- the closed pads touch each other on the centre line -->
    <exclude body1="finger_left" body2="finger_right"/>
  </contact>

  <equality>
    <!-- stiff (5 ms) so the fingers stay symmetric while squeezing a part -->
    <joint name="finger_coupling" joint1="finger_right" joint2="finger_left"
           polycoef="0 1 0 0 0" solref="0.005 1" solimp="0.95 0.99 0.001"/>
  </equality>

  <actuator>
    <motor name="motor_1" joint="joint_1" gear="1" ctrllimited="true" ctrlrange="-300 300"/>
    <motor name="motor_2" joint="joint_2" gear="1" ctrllimited="true" ctrlrange="-300 300"/>
    <motor name="motor_3" joint="joint_3" gear="1" ctrllimited="true" ctrlrange="-200 200"/>
    <motor name="motor_4" joint="joint_4" gear="1" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="motor_5" joint="joint_5" gear="1" ctrllimited="true" ctrlrange="-60 60"/>
    <motor name="motor_6" joint="joint_6" gear="1" ctrllimited="true" ctrlrange="-30 30"/>
    <!-- 800 N/m: about 20 N per finger when closing on a 0.05 m cube (0.025 m error) -->
    <position name="gripper" joint="finger_left" kp="800" ctrllimited="true" ctrlrange="0 0.04"
              forcelimited="true" forcerange="-40 40"/>
  </actuator>
</mujoco>
