<!-- binpick cell: UR5 with a two-finger gripper over the red bin, a Kinect V1
     1.3 m above the task-space, and six demo objects.
     Look around: mujoco-simulate scenes/cell_bin.xml
     Simulation > Load key puts the arm at its ready pose over the task-space. -->
<mujoco model="binpick cell (red bin)">
  <compiler angle="radian" autolimits="true"/>
  <option timestep="0.002" cone="elliptic" impratio="10">
    <flag multiccd="enable"/>
  </option>
  <size nconmax="2000" njmax="8000"/>
  <visual>
    <global offwidth="640" offheight="480"/>
    <map znear="0.01" zfar="4"/>
    <quality shadowsize="4096" offsamples="0"/>
  </visual>
  <include file="../models/ur5/ur5_actuators.xml"/>
  <include file="../models/gripper/gripper_actuators.xml"/>
  <include file="../models/common/cell.xml"/>
  <include file="../models/ur5/ur5.xml"/>
  <include file="../models/environments/red_bin.xml"/>
  <include file="../models/common/demo_objects.xml"/>
  <keyframe>
    <!-- The arm at its ready pose over the task-space, servos aimed there. -->
    <key name="ready" qpos="3.141592654 -1.570796327 1.570796327 -1.570796327 -1.570796327 0 0 0 0.4 0.12 0.02 0.9689124217 0 0 0.2474039593 0.52 -0.1 0.015 0.9887710779 0 0 -0.1494381325 0.36 -0.14 0.05 1 0 0 0 0.55 0.1 0.025 0.6367110828 0.3075676436 0.6367134216 0.3075665139 0.46 0 0.035 1 0 0 0 0.33 0.02 0.025 0.9950041653 0 0 0.09983341665"
         ctrl="3.141592654 -1.570796327 1.570796327 -1.570796327 -1.570796327 0 0"/>
  </keyframe>
</mujoco>
