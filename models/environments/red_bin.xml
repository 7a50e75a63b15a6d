<!-- A red tote: inner floor 0.40 m (x) by 0.60 m (y) (a 600 x 400 mm tote), walls 0.15 m high and
     1 cm thick, inner floor top at z = 0, centred at (0.45, 0). The site
     task_space marks the inner floor: the region the grasp core plans in.
     The tote is drawn as it is and collides through thicker boxes with the same inner faces:
     a 1 cm wall lets a part pressed 5 mm into it out through its outer face, so the wall
     pulled it in, and a wall ending on the floor's top pushed a part in the corner down into
     the floor (9 objects of 30 clutter scenes were jammed in a corner or a wall at 100-700 N,
     up to 28 mm deep, and could not be lifted; README, the choices table). -->
<mujoco>
  <asset>
    <material name="bin_red" rgba="0.72 0.07 0.06 1" specular="0.2" shininess="0.3"/>
    <material name="stand" rgba="0.3 0.3 0.3 1"/>
  </asset>
  <worldbody>
    <body name="bin" pos="0.45 0 0">
      <!-- What the camera sees: the floor and the walls, 1 cm thick. They collide with nothing. -->
      <geom name="bin_floor_visual" type="box" pos="0 0 -0.025" size="0.21 0.31 0.025" material="bin_red" contype="0" conaffinity="0"/>
      <geom name="bin_wall_near_visual" type="box" pos="-0.205 0 0.075" size="0.005 0.31 0.075" material="bin_red" contype="0" conaffinity="0"/>
      <geom name="bin_wall_far_visual" type="box" pos="0.205 0 0.075" size="0.005 0.31 0.075" material="bin_red" contype="0" conaffinity="0"/>
      <geom name="bin_wall_left_visual" type="box" pos="0 0.305 0.075" size="0.2 0.005 0.075" material="bin_red" contype="0" conaffinity="0"/>
      <geom name="bin_wall_right_visual" type="box" pos="0 -0.305 0.075" size="0.2 0.005 0.075" material="bin_red" contype="0" conaffinity="0"/>
      <!-- What collides (group 3: not drawn): the same inner faces and rim; walls 3 cm thick
           outwards, down through the floor, and a floor under all of them. -->
      <geom name="bin_floor" type="box" pos="0 0 -0.025" size="0.23 0.33 0.025" group="3" rgba="0.72 0.07 0.06 0.3"/>
      <geom name="bin_wall_near" type="box" pos="-0.215 0 0.05" size="0.015 0.33 0.1" group="3" rgba="0.72 0.07 0.06 0.3"/>
      <geom name="bin_wall_far" type="box" pos="0.215 0 0.05" size="0.015 0.33 0.1" group="3" rgba="0.72 0.07 0.06 0.3"/>
      <geom name="bin_wall_left" type="box" pos="0 0.315 0.05" size="0.23 0.015 0.1" group="3" rgba="0.72 0.07 0.06 0.3"/>
      <geom name="bin_wall_right" type="box" pos="0 -0.315 0.05" size="0.23 0.015 0.1" group="3" rgba="0.72 0.07 0.06 0.3"/>
      <geom name="bin_stand" type="box" pos="0 0 -0.4" size="0.19 0.28 0.35" material="stand"/>
      <site name="task_space" type="box" pos="0 0 0" size="0.2 0.3 0.0005" rgba="0 0 0 0"/>
    </body>
    <!-- A second Kinect V1 as a tote camera is often mounted: at an angle, 40 deg off vertical,
         1.0 m from the floor's centre (0.45, 0, 0) on the far side from the robot, looking back
         at it, the image upright (world up is image up: the robot at the top), so that the
         robot-side wall's inner face, the side walls and the near wall's rim are in view.
         Not used by trials: binpick render renders it when asked for it. -->
    <camera name="kinect_tilted" pos="1.0927876096865393 0 0.766044443118978"
            xyaxes="0 1 0 -0.766044443118978 0 0.6427876096865393" fovy="49.134342641"/>
  </worldbody>
</mujoco>
