<!--
  Shared settings of the IRB 140 + gripper: compiler (radians everywhere) and the
  default classes used by irb140_body.xml. Included at the top level by irb140.xml
  and lab_cell.xml.
-->
<mujoco>
  <compiler angle="radian" autolimits="false"/>

  <asset>
    <!-- near-white paint (ABB's graphite white, lightened) with a little emission and
         gloss, so the arm reads bright against the lab cell's dark floor -->
    <material name="irb140_paint" rgba="0.95 0.95 0.91 1" emission="0.25" specular="0.4"
              shininess="0.4"/>
  </asset>

  <default>
    <default class="irb140">
      <joint type="hinge" limited="true"/>
      <!-- contype/conaffinity 1: links hit each other (MuJoCo skips parent/child
           pairs) and every obstacle of the cell -->
      <!-- links in irb140_paint; the gripper in steel blue so the tool reads apart
           from the arm -->
      <geom contype="1" conaffinity="1" condim="3" group="0" material="irb140_paint"/>
      <site group="4" rgba="1 0.3 0.1 1" size="0.01"/>
      <!-- axes 1-3: armature = reflected rotor inertia of a geared drive -->
      <default class="irb140_axis">
        <joint armature="1.0" damping="2.0"/>
      </default>
      <default class="irb140_wrist">
        <joint armature="0.1" damping="0.2"/>
      </default>
      <default class="gripper">
        <geom rgba="0.28 0.36 0.5 1"/>
        <default class="gripper_finger">
          <joint type="slide" limited="true" range="0 0.04" armature="0.001" damping="200"/>
        </default>
        <!-- rubber pads: high sliding friction, torsional friction (condim 4) so a
             pinched cube does not swing about the grip axis, and stiffer contacts
             (solref time constant 5 ms) so the squeeze does not sink in -->
        <default class="gripper_pad">
          <geom condim="4" friction="1.5 0.005 0.0001" solref="0.005 1"
                solimp="0.95 0.99 0.001" rgba="0.1 0.1 0.1 1"/>
        </default>
      </default>
    </default>
  </default>
</mujoco>
