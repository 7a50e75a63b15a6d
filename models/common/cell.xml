<!-- What every binpick cell has: the ground, the light, the robot's pedestal
     and the Kinect V1 1.3 m above the task-space. World frame: z up, z = 0 is
     the surface objects rest on (the bin's inner floor or the table top); the
     UR5 base is at the origin and the task-space is centred at (0.45, 0). -->
<mujoco>
  <asset>
    <texture name="ground" type="2d" builtin="checker" rgb1="0.32 0.34 0.36" rgb2="0.28 0.30 0.32"
             width="512" height="512"/>
    <material name="ground" texture="ground" texrepeat="8 8"/>
    <material name="pedestal" rgba="0.25 0.25 0.27 1"/>
    <material name="drop_box" rgba="0.15 0.35 0.7 1"/>
  </asset>
  <worldbody>
    <light name="top" pos="0.45 0 2.5" dir="0 0 -1" directional="true" diffuse="0.7 0.7 0.7"
           specular="0.1 0.1 0.1" castshadow="true"/>
    <geom name="ground" type="plane" pos="0 0 -0.75" size="3 3 0.1" material="ground"/>
    <geom name="pedestal" type="box" pos="0 0 -0.375" size="0.12 0.12 0.375" material="pedestal"/>
    <!-- Kinect V1: 640 x 480, fy = 525 px -> fovy = 2 atan(240 / 525) = 49.134342641 deg.
         Camera x = world -y, camera up = world +x: the robot is at the bottom
         of the image. -->
    <camera name="kinect" pos="0.45 0 1.3" xyaxes="0 -1 0 1 0 0" fovy="49.134342641"/>
    <!-- A view from the side for pictures and videos (not a sensor). -->
    <camera name="overview" pos="1.25 -0.85 0.75" xyaxes="0.73 0.68 0 -0.28 0.3 0.91" fovy="45"/>
    <!-- Drop box for picked objects: reachable, outside the task-space and
         clear of the table (which reaches y = 0.45); 0.30 x 0.24 m inside, so
         a 30 cm foil roll lands in it; the floor is 5 cm thick so that a
         falling object does not pass through it in one time step. -->
    <body name="drop_box" pos="0.15 0.63 -0.2">
      <geom name="drop_floor" type="box" pos="0 0 -0.025" size="0.16 0.13 0.025" material="drop_box"/>
      <geom name="drop_wall_x0" type="box" pos="-0.155 0 0.06" size="0.005 0.13 0.06" material="drop_box"/>
      <geom name="drop_wall_x1" type="box" pos="0.155 0 0.06" size="0.005 0.13 0.06" material="drop_box"/>
      <geom name="drop_wall_y0" type="box" pos="0 -0.125 0.06" size="0.16 0.005 0.06" material="drop_box"/>
      <geom name="drop_wall_y1" type="box" pos="0 0.125 0.06" size="0.16 0.005 0.06" material="drop_box"/>
      <geom name="drop_stand" type="box" pos="0 0 -0.3" size="0.12 0.1 0.25" material="pedestal"/>
      <!-- The zone an object must end in: the box and what piles up in it. -->
      <site name="drop_zone" type="box" pos="0 0 0.1" size="0.15 0.12 0.1" rgba="0 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
