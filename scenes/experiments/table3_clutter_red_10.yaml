# Table III: the paper's baselines beside GDI, clutter in the red bin, 10
# objects; every planner clears the same scenes (one per repeat).
name: table3_clutter_red_10
title: "Table III: strategies compared, clutter in the red bin, 10 objects"
table: III
label: Clutter(Red)
environment: bin
arrangement: clutter
objects: 10
planners: [random, centroid, min_eigen_axis, highest_point, gdi_max, gdi_share, oracle]
seed: 301
k: {min: 6, max: 12}
repeats: 10
pool:
  # Objects an 85 mm two-finger gripper can hold from above in their
  # resting pose with 5 mm to spare on each side (middle dimension at most
  # 75 mm) and that stand above the paper's 25 mm depth margin (smallest
  # dimension at least 25 mm): 16 of the 50. README: "Which objects the
  # experiments use".
  max_middle_dimension_m: 0.075
  min_smallest_dimension_m: 0.025
limits: {max_attempts: 0, max_consecutive_failures: 5}   # 0: 2 x objects + 2
plan:
  # The paper's parameters: l_v 30 px, depth margin 0.025 m, camera at 1.3 m
  # (the cell's Kinect). Fingertips at most 40 mm below the palm point (the
  # 2F-85's pads reach about that far around an object).
  gripper: {opening_px: 30, max_finger_depth_m: 0.04}
  filter: {depth_margin_m: 0.025}
