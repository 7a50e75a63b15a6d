# A first run through the virtual cell (README: the real cell): three
# objects of the experiments' pool stood apart in the red bin, picked by GDI
# as the paper's text reads it (gdi_share). The same file drives
# `binpick serve` (the scene) and `binpick-driver run` (the planner, K, the
# attempt and the limits); `binpick trial` runs it in the simulation alone.
name: separated_red_3
title: "Three separated objects in the red bin: a first run through the virtual cell"
table: extra
label: Seperated(Red)
environment: bin
arrangement: separated
objects: 3
planners: [gdi_share]
seed: 302
k: {per_object: true}
repeats: 1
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
limits: {protocol: paper, max_attempts: 0, max_consecutive_failures: 5}   # 0: 3 x objects
plan:
  # The paper's parameters: l_v 30 px, depth margin 0.025 m, camera at 1.3 m
  # (the cell's Kinect). Fingertips at most 40 mm below the palm point (the
  # 2F-85's pads reach about that far around an object).
  gripper: {opening_px: 30, max_finger_depth_m: 0.04}
  filter: {depth_margin_m: 0.025}
