<!-- A parallel two-finger gripper of the Robotiq 2F-85 class, mounted on the
     UR5 flange (included inside the body tool0; z points out of the flange).
     85 mm stroke (the pads' inner faces at +-42.5 mm when open, touching when closed), fingers on slide joints along x coupled to close
     symmetrically (models/gripper/gripper_actuators.xml), three capsule pads per
     finger (not boxes: MuJoCo 2.2.2 has box-box contact bugs), 7.5 mm apart so
     that they overlap: with two, 15 mm apart, the 7 mm groove between them was a
     ledge a screwdriver's shaft rested on after the fingers opened (README, the
     choices table, "The gripper's links"); the middle one adds no mass. The TCP site
     sits between the pads, 0.150 m from the flange. -->
<mujoco>
  <body name="gripper" childclass="gripper">
    <geom name="gripper_coupling" type="cylinder" size="0.038 0.012" pos="0 0 0.012" rgba="0.15 0.15 0.15 1"/>
    <geom name="gripper_palm" type="box" size="0.05 0.016 0.03" pos="0 0 0.054" rgba="0.2 0.2 0.22 1"/>
    <site name="tcp" pos="0 0 0.150" size="0.004" rgba="0 1 0 0.6" group="4"/>
    <body name="finger_left" pos="-0.0425 0 0">
      <joint name="finger_left" type="slide" axis="1 0 0" range="0 0.0425"/>
      <geom name="finger_left_link" type="box" size="0.006 0.011 0.036" pos="-0.012 0 0.12" rgba="0.3 0.3 0.32 1"/>
      <geom name="finger_left_pad_upper" class="pad" fromto="-0.004 -0.009 0.137 -0.004 0.009 0.137"/>
      <geom name="finger_left_pad_middle" class="pad" fromto="-0.004 -0.009 0.1445 -0.004 0.009 0.1445" mass="0"/>
      <geom name="finger_left_pad_lower" class="pad" fromto="-0.004 -0.009 0.152 -0.004 0.009 0.152"/>
    </body>
    <body name="finger_right" pos="0.0425 0 0">
      <joint name="finger_right" type="slide" axis="-1 0 0" range="0 0.0425"/>
      <geom name="finger_right_link" type="box" size="0.006 0.011 0.036" pos="0.012 0 0.12" rgba="0.3 0.3 0.32 1"/>
      <geom name="finger_right_pad_upper" class="pad" fromto="0.004 -0.009 0.137 0.004 0.009 0.137"/>
      <geom name="finger_right_pad_middle" class="pad" fromto="0.004 -0.009 0.1445 0.004 0.009 0.1445" mass="0"/>
      <geom name="finger_right_pad_lower" class="pad" fromto="0.004 -0.009 0.152 0.004 0.009 0.152"/>
    </body>
  </body>
</mujoco>
