# binpick object catalogue (see include/binpick/objects/catalog.hpp)
objects:
  - name: duct_tape_roll
    category: apc2016
    stands_for: "Scotch/Duck duct tape roll, 48 mm x 18 m"
    dimensions_m: [0.0995184, 0.0995184, 0.048]
    mass_kg: 0.2
    friction: 0.8
    volume_m3: 0.00015821988
    inertia_kg_m2: [0.0002343368, 0.0002343368, 0.0003918737, 0, 0, 0]
    parts: 13
    files:
      visual: "duct_tape_roll/visual.obj"
      collision: ["duct_tape_roll/collision_00.obj", "duct_tape_roll/collision_01.obj", "duct_tape_roll/collision_02.obj", "duct_tape_roll/collision_03.obj", "duct_tape_roll/collision_04.obj", "duct_tape_roll/collision_05.obj", "duct_tape_roll/collision_06.obj", "duct_tape_roll/collision_07.obj", "duct_tape_roll/collision_08.obj", "duct_tape_roll/collision_09.obj", "duct_tape_roll/collision_10.obj", "duct_tape_roll/collision_11.obj", "duct_tape_roll/collision_12.obj"]
  - name: glue_sticks
    category: apc2016
    stands_for: "Elmer's/Cool Shot glue sticks blister pack"
    dimensions_m: [0.14, 0.09, 0.03]
    mass_kg: 0.12
    friction: 0.7
    volume_m3: 0.000370021333
    inertia_kg_m2: [8.77064e-05, 0.00020124730000000001, 0.0002714661, 0, 0, 0]
    parts: 4
    files:
      visual: "glue_sticks/visual.obj"
      collision: ["glue_sticks/collision_00.obj", "glue_sticks/collision_01.obj", "glue_sticks/collision_02.obj", "glue_sticks/collision_03.obj"]
  - name: crayon_box
    category: apc2016
    stands_for: "Crayola 64-count crayon box"
    dimensions_m: [0.145, 0.105, 0.04]
    mass_kg: 0.36
    friction: 0.7
    volume_m3: 0.000603924
    inertia_kg_m2: [0.00037486510000000003, 0.0006732184, 0.0009532680000000001, 0, 0, 0]
    parts: 4
    files:
      visual: "crayon_box/visual.obj"
      collision: ["crayon_box/collision_00.obj", "crayon_box/collision_01.obj", "crayon_box/collision_02.obj", "crayon_box/collision_03.obj"]
  - name: index_cards
    category: apc2016
    stands_for: "Staples 3x5 in ruled index cards, 100-pack"
    dimensions_m: [0.13, 0.078, 0.02]
    mass_kg: 0.15
    friction: 0.7
    volume_m3: 0.000201018667
    inertia_kg_m2: [8.01534e-05, 0.0002146743, 0.0002849584, 0, 0, 0]
    parts: 4
    files:
      visual: "index_cards/visual.obj"
      collision: ["index_cards/collision_00.obj", "index_cards/collision_01.obj", "index_cards/collision_02.obj", "index_cards/collision_03.obj"]
