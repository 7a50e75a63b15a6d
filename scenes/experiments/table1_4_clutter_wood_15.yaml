# Table I row 4: clutter on the wooden table, 15 objects (Pharswan et al., Table I).
name: table1_4_clutter_wood_15
title: "Table I row 4: clutter on the wooden table, 15 objects"
table: I
label: Clutter(Wood)
environment: table
arrangement: clutter
objects: 15
planners: [gdi_max, gdi_share, gdi_share_noise_free, gdi_share_true_segmentation, oracle, gdi_share_memory, oracle_memory]   # both readings of equation 2, one without the noise, one on the true segmentation, the cell's ceiling, and two with a failure memory (results/gap.md)
seed: 104
paper: {not: 15, op: 14, mt: 16, alpha: 93.33, beta: 93.75}
k: {min: 6, max: 12}          # the paper: 6 to 12 in clutter, whatever the count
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
