<!--
  ABB IRB 140 with parallel-jaw gripper, standalone (floor and a light only).
  The robot itself lives in irb140_body.xml / irb140_actuators.xml, shared with
  lab_cell.xml; see models/README.md for frames and conventions.
-->
<mujoco model="irb140">
  <include file="irb140_defaults.xml"/>

  <!-- 1 ms step. Semi-implicit Euler: joint damping is integrated implicitly, the
       drive law (computed outside MJCF) is explicit either way, and Euler is the
       cheapest, well-behaved choice for contact-rich grasping; RK4 buys nothing with
       contacts and "implicit" would only add cost here. Elliptic friction cones with
       impratio 10 (MuJoCo's advice for grasping) keep a pinched part from creeping. -->
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10"/>

  <worldbody>
    <light name="top" directional="true" pos="0 0 3" dir="0 0 -1"/>
    <geom name="floor" type="plane" size="2 2 0.05" rgba="0.5 0.5 0.5 1"/>
    <include file="irb140_body.xml"/>
  </worldbody>

  <include file="irb140_actuators.xml"/>
</mujoco>
