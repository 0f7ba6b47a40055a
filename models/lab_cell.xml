<!--
  The lab cell: the IRB 140 + gripper (the same files as irb140.xml), a table with
  a 0.05 m cube, a back wall, a side cabinet, and the virtual safety walls.

  Virtual walls (vwall_*): drawn only (contype = conaffinity = 0, group 2). Each is a
  thin box whose centre lies on the wall plane and whose local +z axis points INTO the
  safe side; monitors read the plane from geom_xpos and the 3rd column of geom_xmat.
  Their extent is only a drawing: treat each as an infinite plane.
-->
<mujoco model="lab_cell">
  <include file="irb140_defaults.xml"/>

  <!-- same step, integrator and friction cone as irb140.xml (see the reasoning there) -->
  <option timestep="0.001" integrator="Euler" cone="elliptic" impratio="10"/>

  <!-- stills are 1280x720 (RenderSpec's default), so the offscreen buffer is too.
       Contacts (drawn by the renderer) as small discs and thin force arrows: widths
       and heights are relative to the model's mean size, the force arrow is
       map.force / mean mass metres per newton, so a 100 N push on the table draws
       about 6 cm and the cube's own weight stays a stub -->
  <visual>
    <global offwidth="1280" offheight="720"/>
    <scale contactwidth="0.12" contactheight="0.03" forcewidth="0.04"/>
    <map force="0.02"/>
    <rgba contactpoint="1 0.15 0.6 1" contactforce="1 0.85 0.1 1"/>
  </visual>

  <asset>
    <!-- a plain gradient sky instead of black behind the cell -->
    <texture name="sky" type="skybox" builtin="gradient" rgb1="0.62 0.66 0.72"
             rgb2="0.25 0.27 0.30" width="64" height="64"/>
    <!-- a dark slate checker floor (0.25 m squares): the near-white arm stands out
         on it, and the squares give the eye a scale -->
    <texture name="floor" type="2d" builtin="checker" rgb1="0.17 0.19 0.22"
             rgb2="0.23 0.25 0.29" width="512" height="512"/>
    <material name="floor" texture="floor" texrepeat="12 12" reflectance="0.05"/>
  </asset>

  <default>
    <default class="cell">
      <geom contype="1" conaffinity="1" condim="3" group="0" rgba="0.6 0.6 0.62 1"/>
    </default>
    <default class="vwall">
      <geom type="box" contype="0" conaffinity="0" group="2" rgba="0.2 0.6 1 0.12"/>
    </default>
  </default>

  <worldbody>
    <light name="key" pos="1.5 1.0 3.0" dir="-0.4 -0.3 -1" directional="false"
           diffuse="0.7 0.7 0.7" castshadow="true"/>
    <light name="fill" directional="true" pos="0 0 3" dir="0 0 -1" diffuse="0.3 0.3 0.3"
           castshadow="false"/>
    <!-- overview (the default): front-right, 22 deg above, 2.15 m from (0.3, 0, 0.5),
         the middle of the safe region; the whole arm at full reach, the table and the
         walls fit a 16:9 frame with room above for the HUD strip, and the cabinet
         stays behind the arm instead of in front of it -->
    <camera name="overview" pos="1.933 -1.143 1.305" fovy="45"
            xyaxes="0.5736 0.8192 0 -0.3069 0.2149 0.9272"/>
    <!-- top: straight down from 3.3 m, robot +x up the picture, +y to the left: the
         walls' footprint, the table and the cabinet as a plan -->
    <camera name="top" pos="0.25 0.1 3.3" fovy="45" xyaxes="0 -1 0 1 0 0"/>
    <!-- side: from -y, level with the middle of the safe region: heights against the
         table guard and the ceiling wall read directly -->
    <camera name="side" pos="0.25 -3.0 0.65" fovy="40" xyaxes="1 0 0 0 0 1"/>

    <geom name="floor" class="cell" type="plane" size="3 3 0.05" material="floor" rgba="1 1 1 1"/>

    <include file="irb140_body.xml"/>

    <!-- table: x 0.40..0.90, y -0.40..0.40, top at z = 0.20 -->
    <geom name="table" class="cell" type="box" pos="0.65 0 0.1" size="0.25 0.4 0.1"
          rgba="0.55 0.4 0.25 1"/>
    <!-- physical back wall: its face at x = -0.58, solid behind (x < -0.58). A plane,
         not a 2.4 m box: a box's bounding sphere (r 1.56 m) covered the whole arm and
         sent every link to convex narrow-phase against it each step, half of
         MuJoCo's collision time; plane contacts are analytic. Drawn y -1.2..1.2,
         z 0..2; the arm cannot reach past that extent (reach about 1.0 m with the
         gripper), so the infinite plane behaves as the wall. -->
    <geom name="back_wall" class="cell" type="plane" pos="-0.58 0 1.0" xyaxes="0 1 0 0 0 1"
          size="1.2 1.0 0.05" rgba="0.8 0.8 0.78 1"/>
    <!-- side cabinet: x -0.25..0.25, y 0.55..0.95, z 0..1.0 -->
    <geom name="cabinet" class="cell" type="box" pos="0 0.75 0.5" size="0.25 0.2 0.5"
          rgba="0.35 0.4 0.5 1"/>

    <!-- 0.05 m cube resting on the table -->
    <body name="box" pos="0.55 0 0.225">
      <freejoint name="box"/>
      <geom name="box" class="cell" type="box" size="0.025 0.025 0.025" mass="0.2"
            friction="1.0 0.01 0.0001" rgba="0.85 0.2 0.15 1"/>
    </body>

    <!-- virtual walls; xyaxes chosen so that local z (= x cross y) is the inward normal.
         The safe region is x -0.40..0.85, y -0.50..0.50, z 0.22..1.10. -->
    <geom name="vwall_front" class="vwall" pos="0.85 0 0.55"
          xyaxes="0 0 1 0 1 0" size="0.55 0.5 0.001"/>
    <geom name="vwall_back" class="vwall" pos="-0.40 0 0.55"
          xyaxes="0 1 0 0 0 1" size="0.5 0.55 0.001"/>
    <geom name="vwall_left" class="vwall" pos="0.225 0.50 0.55"
          xyaxes="1 0 0 0 0 1" size="0.625 0.55 0.001"/>
    <geom name="vwall_right" class="vwall" pos="0.225 -0.50 0.55"
          xyaxes="0 0 1 1 0 0" size="0.55 0.625 0.001"/>
    <geom name="vwall_ceiling" class="vwall" pos="0.225 0 1.10"
          xyaxes="0 1 0 1 0 0" size="0.5 0.625 0.001"/>
    <geom name="vwall_table" class="vwall" pos="0.625 0 0.22"
          xyaxes="1 0 0 0 1 0" size="0.225 0.4 0.001"/>
  </worldbody>

  <include file="irb140_actuators.xml"/>
</mujoco>
