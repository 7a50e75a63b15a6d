# Task-space of scenes/cell_bin.xml in the world: the site task_space's corners (the tote's inner floor), for the camera kinect_tilted at an angle.
roi:
  tote:
    corners: [[0.25, -0.3, 0.0005], [0.65, -0.3, 0.0005], [0.65, 0.3, 0.0005], [0.25, 0.3, 0.0005]]
    height_m: 0.3
    inset_m: 0.01
