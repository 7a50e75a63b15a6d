# An example binpick cell file: the simulated cell's values (scenes/cell_bin.xml,
# models/common/cell.xml), for a UR5 (CB3) with a Robotiq 2F-85 and a Kinect V1
# over a 600 x 400 mm tote. Copy it, edit it for your cell, and check it:
#
#   binpick-driver check my_cell.yaml
#
# (reads and validates the file and checks the arm's reach over the task-space
# with the closed-form IK; it contacts no server). Every key is described in
# include/binpick/driver/cell_file.hpp. Unknown keys are errors, so a misspelt
# key never passes silently. Units are in the key names: _m metres, _rad
# radians, _s seconds, _ms milliseconds, _hz hertz, _n newtons.
#
# Poses (X_a_b: frame b in frame a) are written
#   {translation_m: [x, y, z], rotation: [[r00, r01, r02], [r10, r11, r12], [r20, r21, r22]]}
# (the rotation matrix's rows; orthonormal to 1e-6, determinant +1), or in the
# controller's own form, as PolyScope shows a pose (the rotation vector: unit
# axis times angle):
#   {translation_m: [x, y, z], rotation_vector_rad: [rx, ry, rz]}

controller:                 # the UR controller
  address: 192.168.1.10     # its host name or IPv4 address (Settings > System > Network)
  rtde_port: 30004
  script_port: 30002        # the secondary interface, where URScript programs go
  dashboard_port: 29999
  rtde_frequency_hz: 125    # 125 on a CB3; an e-Series streams up to 500
  stale_periods: 3          # the RTDE stream is stale when no package came in 3 periods (24 ms)

gripper:                    # Robotiq 2F-85 on its URCap socket (the URCap runs on the controller)
  address: 192.168.1.10     # leave out to use controller.address
  port: 63352
  speed_m_s: 0.15           # finger speed, [0.02, 0.15]
  open_force_n: 20          # force limit while opening, [20, 235]
  timeout_ms: 3000          # longest wait for the fingers to stop

camera:
  source: kinect            # kinect: a Kinect V1 through libfreenect;
  device_index: 0           #   its libfreenect device number, [0, 7]
  # source: stream          # or a depth frame server:
  # host: 192.168.1.20
  # port: 5555
  intrinsics:               # of the depth image [px]; the Kinect V1's nominal ones: replace
    width: 640              # them with your calibration's (a ROS camera_info's K matrix:
    height: 480             # fx = K[0], cx = K[2], fy = K[4], cy = K[5])
    fx: 525
    fy: 525
    cx: 319.5
    cy: 239.5
  # The camera frame (x right in the image, y down, z along the optical axis)
  # in the robot's base frame, from a hand-eye calibration. Here: 1.3 m above
  # the task-space centre looking straight down, image x along base -y and
  # image y along base -x (the robot at the bottom of the image).
  X_base_camera:
    translation_m: [0.45, 0, 1.3]
    rotation:
      - [0, -1, 0]
      - [-1, 0, 0]
      - [0, 0, -1]

arm:
  # The robot's base (the controller's base frame) in the world of the trial.
  # The world: z up, z = 0 the surface objects rest on. In the simulated cell
  # the base is the world's origin.
  X_world_base:
    translation_m: [0, 0, 0]
    rotation_vector_rad: [0, 0, 0]
  # X_tool0_tcp: the flange to the TCP, the centre between the gripper's pads.
  # Set the same TCP on the controller (Installation > TCP).
  tcp_offset:
    translation_m: [0, 0, 0.150]
    rotation_vector_rad: [0, 0, 0]
  # The home joints [rad], base first. The arm waits here, out of the
  # camera's view, while the camera looks, and it lets the objects it picked
  # go here, over the drop box: put the drop box under the TCP at these
  # joints. Within the UR5's limits (+-2 pi; the elbow +-pi). These are the
  # simulated cell's home: the TCP 0.18 m above its drop box, at (0.15, 0.63,
  # 0.19) m, pointing down as at the ready joints (pi, -pi/2, pi/2, -pi/2,
  # -pi/2, 0: over the task-space, in the camera's view), in their branch.
  home_joints_rad: [4.3093, -1.1940, 1.3528, -1.7296, -1.5708, 1.1677]

task_space:                 # the box the arm picks in, world frame
  centre_m: [0.45, 0, 0]    # the centre of its floor (the tote's inner floor)
  half_extent_m: [0.2, 0.3] # x, y: a 0.40 x 0.60 m floor
  height_m: 0.45            # how high above the floor the arm may go when picking: the lift goes
                            # 0.30 m above the floor, and in a bin until an object hanging from
                            # the fingers clears the rim (0.41 m for a standing 21 cm bottle)
  walls: true               # a bin; false for a table (then wall_height_m: 0)
  wall_height_m: 0.15       # the rim above the floor

limits:                     # caps: nothing sent to the arm exceeds them
  joint_speed_rad_s: 1.05   # movej's speed, (0, 3.15]
  joint_accel_rad_s2: 1.4   # movej's acceleration, (0, 40]
  descent_speed_m_s: 0.1    # the guarded descent's speed, (0, 0.25]
  descent_accel_m_s2: 0.5   # its acceleration, (0, 5]
