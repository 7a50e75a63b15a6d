<!-- A red tote: inner floor 0.40 m (x) by 0.60 m (y) (a 600 x 400 mm tote), walls 0.15 m high and
     1 cm thick, inner floor top at z = 0, centred at (0.45, 0). The site
     task_space marks the inner floor: the region the grasp core plans in. -->
<mujoco>
  <asset>
    <material name="bin_red" rgba="0.72 0.07 0.06 1" specular="0.2" shininess="0.3"/>
    <material name="stand" rgba="0.3 0.3 0.3 1"/>
  </asset>
  <worldbody>
    <body name="bin" pos="0.45 0 0">
      <geom name="bin_floor" type="box" pos="0 0 -0.025" size="0.21 0.31 0.025" material="bin_red"/>
      <geom name="bin_wall_near" type="box" pos="-0.205 0 0.075" size="0.005 0.31 0.075" material="bin_red"/>
      <geom name="bin_wall_far" type="box" pos="0.205 0 0.075" size="0.005 0.31 0.075" material="bin_red"/>
      <geom name="bin_wall_left" type="box" pos="0 0.305 0.075" size="0.2 0.005 0.075" material="bin_red"/>
      <geom name="bin_wall_right" type="box" pos="0 -0.305 0.075" size="0.2 0.005 0.075" material="bin_red"/>
      <geom name="bin_stand" type="box" pos="0 0 -0.4" size="0.19 0.28 0.35" material="stand"/>
      <site name="task_space" type="box" pos="0 0 0" size="0.2 0.3 0.0005" rgba="0 0 0 0"/>
    </body>
  </worldbody>
</mujoco>
