<?xml version="1.0"?>
<!--
  UR5 (CB3) for binpick: the single source of truth for the arm's kinematics.
  See README.md in this folder for the frames, the numbers and where they come from.

  Kinematics: UR's standard DH parameters (d1 0.089159, a2 -0.425, a3 -0.39225, d4 0.10915,
  d5 0.09465, d6 0.0823; alpha = pi/2, 0, 0, pi/2, -pi/2, 0). A DH step
  Rz(q_i) Tz(d_i) Tx(a_i) Rx(alpha_i) is split so that every joint rotates about its own z:
  joint i's origin is Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i) (Tz commutes with Rz), written here as
  xyz = (a_{i-1}, -sin(alpha_{i-1}) d_i, cos(alpha_{i-1}) d_i), rpy = (alpha_{i-1}, 0, 0).
  base_link is the DH base frame and tool0 the DH frame 6 (the flange), so the forward
  kinematics base_link -> tool0 equal the DH forward kinematics exactly.

  Link frames sit on each link's proximal joint axis (the "modified DH" frames), which is the
  frame UR's published centres of mass are quoted in by FACTS.md. Inertias: solid cylinders sized
  like the links, about the COM, axes along the link frame. Units: m, kg, kg m^2, rad, rad/s, N m.
-->
<robot name="ur5">

  <!-- Base: mounting flange and joint-1 housing below the shoulder. COM not published: taken at
       the centre of the cylinder. -->
  <link name="base_link">
    <inertial>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <mass value="4.0"/>
      <inertia ixx="0.00725833" ixy="0" ixz="0" iyy="0.00725833" iyz="0" izz="0.01125"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.07"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.035" rpy="0 0 0"/>
      <geometry><cylinder radius="0.075" length="0.07"/></geometry>
    </collision>
  </link>

  <!-- Shoulder: frame at the shoulder height d1 on the joint-1 axis, z up. Inertia: cylinder
       r 0.06, l 0.15 along z. -->
  <link name="shoulder_link">
    <inertial>
      <origin xyz="0 -0.00193 -0.02561" rpy="0 0 0"/>
      <mass value="3.7"/>
      <inertia ixx="0.0102675" ixy="0" ixz="0" iyy="0.0102675" iyz="0" izz="0.00666"/>
    </inertial>
    <visual>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
  </link>

  <!-- Upper arm: frame on the joint-2 axis (z) at the shoulder; the elbow is at x = a2 = -0.425.
       The tube runs 0.136 m out along z. Inertia: cylinder r 0.06, l 0.425 along x. -->
  <link name="upper_arm_link">
    <inertial>
      <origin xyz="-0.2125 0 0.11336" rpy="0 0 0"/>
      <mass value="8.393"/>
      <inertia ixx="0.0151074" ixy="0" ixz="0" iyy="0.133886" iyz="0" izz="0.133886"/>
    </inertial>
    <!-- shoulder-lift housing -->
    <visual>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 0.12" rpy="0 0 0"/>
      <geometry><cylinder radius="0.06" length="0.12"/></geometry>
    </collision>
    <!-- tube -->
    <visual>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.425"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.2125 0 0.136" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.045" length="0.425"/></geometry>
    </collision>
    <!-- elbow housing -->
    <visual>
      <origin xyz="-0.425 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.425 0 0.076" rpy="0 0 0"/>
      <geometry><cylinder radius="0.05" length="0.14"/></geometry>
    </collision>
  </link>

  <!-- Forearm: frame on the elbow axis (z); wrist 1 is at (a3, 0, d4) = (-0.39225, 0, 0.10915).
       Inertia: cylinder r 0.045, l 0.39225 along x. -->
  <link name="forearm_link">
    <inertial>
      <origin xyz="-0.24225 0 0.0265" rpy="0 0 0"/>
      <mass value="2.275"/>
      <inertia ixx="0.00230344" ixy="0" ixz="0" iyy="0.030321" iyz="0" izz="0.030321"/>
    </inertial>
    <visual>
      <origin xyz="-0.196125 0 0.0165" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.39225"/></geometry>
    </visual>
    <collision>
      <origin xyz="-0.196125 0 0.0165" rpy="0 1.5707963267948966 0"/>
      <geometry><cylinder radius="0.038" length="0.39225"/></geometry>
    </collision>
  </link>

  <!-- Wrist 1: frame on the joint-4 axis (z); wrist 2's axis is -y, its origin at y = -d5.
       Inertia: cylinder r 0.045, l 0.12 along z. -->
  <link name="wrist_1_link">
    <inertial>
      <origin xyz="0 -0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00207992" ixy="0" ixz="0" iyy="0.00207992" iyz="0" izz="0.00123424"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
  </link>

  <!-- Wrist 2: frame on the joint-5 axis (z); wrist 3's axis is +y, the flange at y = d6.
       Inertia: cylinder r 0.045, l 0.12 along z. -->
  <link name="wrist_2_link">
    <inertial>
      <origin xyz="0 0.01634 -0.0018" rpy="0 0 0"/>
      <mass value="1.219"/>
      <inertia ixx="0.00207992" ixy="0" ixz="0" iyy="0.00207992" iyz="0" izz="0.00123424"/>
    </inertial>
    <!-- joint-5 housing -->
    <visual>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.03" rpy="0 0 0"/>
      <geometry><cylinder radius="0.045" length="0.12"/></geometry>
    </collision>
    <!-- joint-6 housing, out to just short of the flange -->
    <visual>
      <origin xyz="0 0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0.04 0" rpy="1.5707963267948966 0 0"/>
      <geometry><cylinder radius="0.04" length="0.06"/></geometry>
    </collision>
  </link>

  <!-- Wrist 3: the tool flange; frame at the flange face, z out of it (= DH frame 6).
       Inertia: cylinder r 0.0375, l 0.025 along z. -->
  <link name="wrist_3_link">
    <inertial>
      <origin xyz="0 0 -0.001159" rpy="0 0 0"/>
      <mass value="0.1879"/>
      <inertia ixx="7.58451e-05" ixy="0" ixz="0" iyy="7.58451e-05" iyz="0" izz="0.000132117"/>
    </inertial>
    <visual>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.02"/></geometry>
    </visual>
    <collision>
      <origin xyz="0 0 -0.01" rpy="0 0 0"/>
      <geometry><cylinder radius="0.0375" length="0.02"/></geometry>
    </collision>
  </link>

  <!-- Tool frame at the flange (massless): grippers attach here. -->
  <link name="tool0"/>

  <!-- Joint i: origin Tx(a_{i-1}) Rx(alpha_{i-1}) Tz(d_i), rotation about z. -->
  <joint name="shoulder_pan_joint" type="revolute">
    <parent link="base_link"/>
    <child link="shoulder_link"/>
    <origin xyz="0 0 0.089159" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <joint name="shoulder_lift_joint" type="revolute">
    <parent link="shoulder_link"/>
    <child link="upper_arm_link"/>
    <origin xyz="0 0 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="150"/>
  </joint>

  <!-- The elbow is limited to +-pi: beyond that the forearm runs into the upper arm. -->
  <joint name="elbow_joint" type="revolute">
    <parent link="upper_arm_link"/>
    <child link="forearm_link"/>
    <origin xyz="-0.425 0 0" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-3.141592653589793" upper="3.141592653589793" velocity="3.141592653589793" effort="150"/>
  </joint>

  <joint name="wrist_1_joint" type="revolute">
    <parent link="forearm_link"/>
    <child link="wrist_1_link"/>
    <origin xyz="-0.39225 0 0.10915" rpy="0 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <joint name="wrist_2_joint" type="revolute">
    <parent link="wrist_1_link"/>
    <child link="wrist_2_link"/>
    <origin xyz="0 -0.09465 0" rpy="1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <joint name="wrist_3_joint" type="revolute">
    <parent link="wrist_2_link"/>
    <child link="wrist_3_link"/>
    <origin xyz="0 0.0823 0" rpy="-1.5707963267948966 0 0"/>
    <axis xyz="0 0 1"/>
    <limit lower="-6.283185307179586" upper="6.283185307179586" velocity="3.141592653589793" effort="28"/>
  </joint>

  <joint name="wrist_3_tool0_fixed_joint" type="fixed">
    <parent link="wrist_3_link"/>
    <child link="tool0"/>
    <origin xyz="0 0 0" rpy="0 0 0"/>
  </joint>

</robot>
