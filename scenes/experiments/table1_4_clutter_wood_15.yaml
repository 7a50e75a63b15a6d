# Table I row 4: clutter on the wooden table, 15 objects (Pharswan et al., Table I).
name: table1_4_clutter_wood_15
title: "Table I row 4: clutter on the wooden table, 15 objects"
table: I
label: Clutter(Wood)
environment: table
arrangement: clutter
objects: 15
planners: [gdi_max, gdi_share, gdi_share_noise_free, gdi_share_true_segmentation, oracle, gdi_share_memory, oracle_memory,
           gdi_share_failure_cap, gdi_plus, gdi_share_rank1, gdi_share_lv_opening, gdi_share_oracle_execution,
           oracle_gdi_execution, gdi_share_true_segmentation_noisy]
  # both readings of equation 2, one without the noise, one on the true segmentation, the cell's ceiling, two
  # with a failure memory, one under the failure-cap protocol, GDI+ (README: "GDI+"), rank 1 only, the fingers
  # opened to l_v, and the gap ledger's cross rows (results/gap.md: each grasp executed the other's way, the
  # true segmentation on noisy depth)
seed: 104
paper: {not: 15, op: 14, mt: 16, alpha: 93.33, beta: 93.75}
k: {min: 6, max: 12}          # the paper: 6 to 12 in clutter, whatever the count
repeats: 10
pool:
  # Decided from the oracle's isolation table (results/objects.md,
  # results/objects_outside_pool.md): the objects it picks alone in at least
  # 97 % of their resting poses, less the marker, the mouse trap and the
  # pencil box (thinner than the paper's 25 mm depth margin: stage 2 cannot
  # see them) and the tennis ball can (standing 245 mm tall it took 24 of
  # the oracle's 52 Table I collisions and met the arm's wrist in 159
  # attempts: results/pool_with_tennis_ball_can/). 16 of the 50, in the
  # catalogue's order. README: "Which objects the experiments use".
  names: [water_bottle, soap_bar, toothbrush_pack, dry_erase_eraser, bottle_brush, flashlight,
          baseball, light_bulb, deodorant_stick, foil_roll, brush, stapler, banana, spray_can,
          screwdriver, toy_car]
limits: {protocol: paper, max_attempts: 0, max_consecutive_failures: 5}   # paper: until cleared, every cluster ranked, 0: 3 x objects trials; 5 plans in a row with nothing to execute end a run
band: {draws: 10, repeats: 3, planners: [gdi_share]}   # the cell's uncertainty (tables.md): gdi_share on the first 3 scenes in 10 drawn cells
plan:
  # The paper's parameters: l_v 30 px, depth margin 0.025 m, camera at 1.3 m
  # (the cell's Kinect). Fingertips at most 40 mm below the palm point (the
  # 2F-85's pads reach about that far around an object).
  gripper: {opening_px: 30, max_finger_depth_m: 0.04}
  filter: {depth_margin_m: 0.025}
