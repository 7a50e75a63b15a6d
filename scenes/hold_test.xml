<!-- The gripper hold test's cell: the UR5 and gripper over the wooden table
     with a box, a cylinder and a sphere to pick (tests/sim/arm_test.cpp).
     Look around: mujoco-simulate scenes/hold_test.xml
     Simulation > Load key puts the arm at its ready pose over the task-space. -->
<mujoco model="binpick hold test">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="10">
    <flag multiccd="enable"/>
  </option>
  <size nconmax="500" njmax="2000"/>
  <visual>
    <global offwidth="640" offheight="480"/>
  </visual>
  <include file="../models/ur5/ur5_actuators.xml"/>
  <include file="../models/gripper/gripper_actuators.xml"/>
  <include file="../models/common/cell.xml"/>
  <include file="../models/ur5/ur5.xml"/>
  <include file="../models/environments/wooden_table.xml"/>
  <worldbody>
    <body name="hold_box" pos="0.45 -0.15 0.03">
      <freejoint/>
      <geom type="box" size="0.025 0.02 0.03" mass="0.15" rgba="0.2 0.4 0.85 1" friction="0.8 0.005 0.0001"/>
    </body>
    <body name="hold_cylinder" pos="0.45 0 0.05">
      <freejoint/>
      <geom type="cylinder" size="0.025 0.05" mass="0.2" rgba="0.9 0.9 0.88 1" friction="0.8 0.005 0.0001"/>
    </body>
    <body name="hold_sphere" pos="0.45 0.15 0.03">
      <freejoint/>
      <geom type="sphere" size="0.03" mass="0.1" rgba="0.9 0.8 0.2 1" friction="0.8 0.005 0.0001"/>
    </body>
  </worldbody>
  <keyframe>
    <!-- The arm at its ready pose over the task-space, servos aimed there. -->
    <key name="ready" qpos="3.141592654 -1.570796327 1.570796327 -1.570796327 -1.570796327 0 0 0 0.45 -0.15 0.03 1 0 0 0 0.45 0 0.05 1 0 0 0 0.45 0.15 0.03 1 0 0 0"
         ctrl="3.141592654 -1.570796327 1.570796327 -1.570796327 -1.570796327 0 0"/>
  </keyframe>
</mujoco>
