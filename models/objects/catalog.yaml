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
  - name: pencil_box
    category: apc2016
    stands_for: "Ticonderoga pencils, box of 12"
    dimensions_m: [0.195, 0.048, 0.016]
    mass_kg: 0.09
    friction: 0.7
    volume_m3: 0.000147730667
    inertia_kg_m2: [1.8808700000000002e-05, 0.0002852948, 0.0003003392, 0, 0, 0]
    parts: 4
    files:
      visual: "pencil_box/visual.obj"
      collision: ["pencil_box/collision_00.obj", "pencil_box/collision_01.obj", "pencil_box/collision_02.obj", "pencil_box/collision_03.obj"]
  - name: tennis_ball_can
    category: arc2017
    stands_for: "Penn tennis ball can, 3 balls"
    dimensions_m: [0.075634, 0.075634, 0.245]
    mass_kg: 0.21
    friction: 0.7
    volume_m3: 0.001048029638
    inertia_kg_m2: [0.0011237290000000002, 0.0011237290000000002, 0.00014299400000000002, 0, 0, 0]
    parts: 4
    files:
      visual: "tennis_ball_can/visual.obj"
      collision: ["tennis_ball_can/collision_00.obj", "tennis_ball_can/collision_01.obj", "tennis_ball_can/collision_02.obj", "tennis_ball_can/collision_03.obj"]
  - name: water_bottle
    category: apc2016
    stands_for: "Dasani 500 ml water bottle, full"
    dimensions_m: [0.0654354, 0.0654354, 0.21]
    mass_kg: 0.52
    friction: 0.6
    volume_m3: 0.000602903814
    inertia_kg_m2: [0.001610784, 0.001610784, 0.000261716, 0, 0, 0]
    parts: 7
    files:
      visual: "water_bottle/visual.obj"
      collision: ["water_bottle/collision_00.obj", "water_bottle/collision_01.obj", "water_bottle/collision_02.obj", "water_bottle/collision_03.obj", "water_bottle/collision_04.obj", "water_bottle/collision_05.obj", "water_bottle/collision_06.obj"]
  - name: soap_bar
    category: apc2016
    stands_for: "Dove beauty bar, 113 g"
    dimensions_m: [0.095, 0.06, 0.033]
    mass_kg: 0.113
    friction: 0.5
    volume_m3: 0.000143172
    inertia_kg_m2: [3.3854539999999995e-05, 7.746287999999999e-05, 9.483275e-05, 0, 0, 0]
    parts: 4
    files:
      visual: "soap_bar/visual.obj"
      collision: ["soap_bar/collision_00.obj", "soap_bar/collision_01.obj", "soap_bar/collision_02.obj", "soap_bar/collision_03.obj"]
  - name: toothbrush_pack
    category: apc2016
    stands_for: "Oral-B toothbrush blister pack"
    dimensions_m: [0.22, 0.07, 0.025]
    mass_kg: 0.06
    friction: 0.6
    volume_m3: 0.000379474
    inertia_kg_m2: [2.7055700000000003e-05, 0.00024311730000000002, 0.00026405250000000003, 0, 0, 0]
    parts: 4
    files:
      visual: "toothbrush_pack/visual.obj"
      collision: ["toothbrush_pack/collision_00.obj", "toothbrush_pack/collision_01.obj", "toothbrush_pack/collision_02.obj", "toothbrush_pack/collision_03.obj"]
  - name: hand_weight
    category: apc2016
    stands_for: "Fitness Gear 3 lb hex dumbbell"
    dimensions_m: [0.18, 0.08, 0.069282]
    mass_kg: 1.36
    friction: 0.9
    volume_m3: 0.000407279459
    inertia_kg_m2: [0.0007575100000000001, 0.006122140000000001, 0.006122141, 0, 0, 0]
    parts: 6
    files:
      visual: "hand_weight/visual.obj"
      collision: ["hand_weight/collision_00.obj", "hand_weight/collision_01.obj", "hand_weight/collision_02.obj", "hand_weight/collision_03.obj", "hand_weight/collision_04.obj", "hand_weight/collision_05.obj"]
  - name: dry_erase_eraser
    category: apc2016
    stands_for: "Expo dry-erase block eraser"
    dimensions_m: [0.13, 0.05, 0.035]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 0.000193722667
    inertia_kg_m2: [1.588714e-05, 8.347856e-05, 8.825539e-05, 0, 0, 0]
    parts: 5
    files:
      visual: "dry_erase_eraser/visual.obj"
      collision: ["dry_erase_eraser/collision_00.obj", "dry_erase_eraser/collision_01.obj", "dry_erase_eraser/collision_02.obj", "dry_erase_eraser/collision_03.obj", "dry_erase_eraser/collision_04.obj"]
  - name: bottle_brush
    category: apc2016
    stands_for: "Dr. Brown's bottle brush"
    dimensions_m: [0.28, 0.0490392, 0.0490392]
    mass_kg: 0.05
    friction: 0.8
    volume_m3: 0.000200887507
    inertia_kg_m2: [1.44065e-05, 0.0001588538, 0.0001568268, 0, 1.4540600000000001e-05, 0]
    parts: 5
    files:
      visual: "bottle_brush/visual.obj"
      collision: ["bottle_brush/collision_00.obj", "bottle_brush/collision_01.obj", "bottle_brush/collision_02.obj", "bottle_brush/collision_03.obj", "bottle_brush/collision_04.obj"]
  - name: toilet_brush
    category: arc2017
    stands_for: "Clorox toilet bowl brush"
    dimensions_m: [0.2925, 0.0784628, 0.0784628]
    mass_kg: 0.14
    friction: 0.8
    volume_m3: 0.000427003924
    inertia_kg_m2: [9.90408e-05, 0.000559451, 0.0005435323, 0, 7.762780000000001e-05, 0]
    parts: 5
    files:
      visual: "toilet_brush/visual.obj"
      collision: ["toilet_brush/collision_00.obj", "toilet_brush/collision_01.obj", "toilet_brush/collision_02.obj", "toilet_brush/collision_03.obj", "toilet_brush/collision_04.obj"]
  - name: scissors
    category: arc2017
    stands_for: "Fiskars 8 in scissors"
    dimensions_m: [0.1673654, 0.0724672, 0.0067336]
    mass_kg: 0.08
    friction: 0.6
    volume_m3: 2.3419394e-05
    inertia_kg_m2: [1.57276e-05, 0.0001828823, 0.000198211, 0, 1.5404000000000001e-06, 0]
    parts: 13
    files:
      visual: "scissors/visual.obj"
      collision: ["scissors/collision_00.obj", "scissors/collision_01.obj", "scissors/collision_02.obj", "scissors/collision_03.obj", "scissors/collision_04.obj", "scissors/collision_05.obj", "scissors/collision_06.obj", "scissors/collision_07.obj", "scissors/collision_08.obj", "scissors/collision_09.obj", "scissors/collision_10.obj", "scissors/collision_11.obj", "scissors/collision_12.obj"]
  - name: flashlight
    category: arc2017
    stands_for: "Maglite-style LED flashlight, 2 AA"
    dimensions_m: [0.037675, 0.037675, 0.172]
    mass_kg: 0.17
    friction: 0.7
    volume_m3: 0.000120530909
    inertia_kg_m2: [0.0004694205, 0.0004694205, 2.02511e-05, 0, 0, 0]
    parts: 5
    files:
      visual: "flashlight/visual.obj"
      collision: ["flashlight/collision_00.obj", "flashlight/collision_01.obj", "flashlight/collision_02.obj", "flashlight/collision_03.obj", "flashlight/collision_04.obj"]
  - name: mesh_pencil_cup
    category: apc2016
    stands_for: "Rolodex jumbo mesh pencil cup"
    dimensions_m: [0.10748, 0.10748, 0.136]
    mass_kg: 0.14
    friction: 0.7
    volume_m3: 0.000154380346
    inertia_kg_m2: [0.000428724, 0.000428724, 0.0003194854, 0, 0, 0]
    parts: 14
    files:
      visual: "mesh_pencil_cup/visual.obj"
      collision: ["mesh_pencil_cup/collision_00.obj", "mesh_pencil_cup/collision_01.obj", "mesh_pencil_cup/collision_02.obj", "mesh_pencil_cup/collision_03.obj", "mesh_pencil_cup/collision_04.obj", "mesh_pencil_cup/collision_05.obj", "mesh_pencil_cup/collision_06.obj", "mesh_pencil_cup/collision_07.obj", "mesh_pencil_cup/collision_08.obj", "mesh_pencil_cup/collision_09.obj", "mesh_pencil_cup/collision_10.obj", "mesh_pencil_cup/collision_11.obj", "mesh_pencil_cup/collision_12.obj", "mesh_pencil_cup/collision_13.obj"]
  - name: dog_bowl
    category: apc2016
    stands_for: "Platinum Pets stainless steel dog bowl, 2 cups"
    dimensions_m: [0.1791332, 0.1791332, 0.055]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000108942483
    inertia_kg_m2: [0.0005371982, 0.0005371982, 0.0009351450000000001, 0, 0, 0]
    parts: 14
    files:
      visual: "dog_bowl/visual.obj"
      collision: ["dog_bowl/collision_00.obj", "dog_bowl/collision_01.obj", "dog_bowl/collision_02.obj", "dog_bowl/collision_03.obj", "dog_bowl/collision_04.obj", "dog_bowl/collision_05.obj", "dog_bowl/collision_06.obj", "dog_bowl/collision_07.obj", "dog_bowl/collision_08.obj", "dog_bowl/collision_09.obj", "dog_bowl/collision_10.obj", "dog_bowl/collision_11.obj", "dog_bowl/collision_12.obj", "dog_bowl/collision_13.obj"]
  - name: baseball
    category: apc2016
    stands_for: "Rawlings official baseball"
    dimensions_m: [0.073367, 0.073367, 0.074]
    mass_kg: 0.145
    friction: 0.8
    volume_m3: 0.000206185858
    inertia_kg_m2: [7.805305e-05, 7.805305e-05, 7.761119e-05, 0, 0, 0]
    parts: 6
    files:
      visual: "baseball/visual.obj"
      collision: ["baseball/collision_00.obj", "baseball/collision_01.obj", "baseball/collision_02.obj", "baseball/collision_03.obj", "baseball/collision_04.obj", "baseball/collision_05.obj"]
  - name: light_bulb
    category: apc2016
    stands_for: "GE soft white 60 W A19 light bulb"
    dimensions_m: [0.059199, 0.059199, 0.11]
    mass_kg: 0.03
    friction: 0.5
    volume_m3: 0.000139836877
    inertia_kg_m2: [2.371356e-05, 2.371356e-05, 8.86322e-06, 0, 0, 0]
    parts: 7
    files:
      visual: "light_bulb/visual.obj"
      collision: ["light_bulb/collision_00.obj", "light_bulb/collision_01.obj", "light_bulb/collision_02.obj", "light_bulb/collision_03.obj", "light_bulb/collision_04.obj", "light_bulb/collision_05.obj", "light_bulb/collision_06.obj"]
  - name: sippy_cup
    category: apc2016
    stands_for: "Munchkin/Easter-turtle sippy cup (no lid)"
    dimensions_m: [0.075634, 0.075634, 0.12]
    mass_kg: 0.08
    friction: 0.7
    volume_m3: 8.4197034e-05
    inertia_kg_m2: [0.0001563754, 0.0001563754, 8.30328e-05, 0, 0, 0]
    parts: 14
    files:
      visual: "sippy_cup/visual.obj"
      collision: ["sippy_cup/collision_00.obj", "sippy_cup/collision_01.obj", "sippy_cup/collision_02.obj", "sippy_cup/collision_03.obj", "sippy_cup/collision_04.obj", "sippy_cup/collision_05.obj", "sippy_cup/collision_06.obj", "sippy_cup/collision_07.obj", "sippy_cup/collision_08.obj", "sippy_cup/collision_09.obj", "sippy_cup/collision_10.obj", "sippy_cup/collision_11.obj", "sippy_cup/collision_12.obj", "sippy_cup/collision_13.obj"]
  - name: composition_book
    category: arc2017
    stands_for: "Mead composition book, 100 sheets"
    dimensions_m: [0.248, 0.19, 0.01]
    mass_kg: 0.3
    friction: 0.7
    volume_m3: 0.000470309333
    inertia_kg_m2: [0.000903053, 0.001537533, 0.0024356010000000003, 0, 0, 0]
    parts: 4
    files:
      visual: "composition_book/visual.obj"
      collision: ["composition_book/collision_00.obj", "composition_book/collision_01.obj", "composition_book/collision_02.obj", "composition_book/collision_03.obj"]
  - name: dvd_case
    category: apc2016
    stands_for: "DVD in its keep case"
    dimensions_m: [0.19, 0.135, 0.015]
    mass_kg: 0.1
    friction: 0.5
    volume_m3: 0.000382072667
    inertia_kg_m2: [0.0001524987, 0.00030090520000000003, 0.00044969160000000004, 0, 0, 0]
    parts: 4
    files:
      visual: "dvd_case/visual.obj"
      collision: ["dvd_case/collision_00.obj", "dvd_case/collision_01.obj", "dvd_case/collision_02.obj", "dvd_case/collision_03.obj"]
  - name: joke_book
    category: apc2016
    stands_for: "Laugh-Out-Loud Jokes for Kids paperback"
    dimensions_m: [0.19, 0.13, 0.012]
    mass_kg: 0.15
    friction: 0.7
    volume_m3: 0.000294924
    inertia_kg_m2: [0.0002117896, 0.0004511663, 0.0006593825, 0, 0, 0]
    parts: 4
    files:
      visual: "joke_book/visual.obj"
      collision: ["joke_book/collision_00.obj", "joke_book/collision_01.obj", "joke_book/collision_02.obj", "joke_book/collision_03.obj"]
  - name: binder
    category: arc2017
    stands_for: "Avery 1 in ring binder"
    dimensions_m: [0.29, 0.265, 0.045]
    mass_kg: 0.45
    friction: 0.6
    volume_m3: 0.003416202
    inertia_kg_m2: [0.0026742600000000004, 0.0031909150000000003, 0.00571589, 0, 0, 0]
    parts: 4
    files:
      visual: "binder/visual.obj"
      collision: ["binder/collision_00.obj", "binder/collision_01.obj", "binder/collision_02.obj", "binder/collision_03.obj"]
  - name: ice_cube_tray
    category: arc2017
    stands_for: "Plastic ice cube tray, 2 x 6 cells"
    dimensions_m: [0.24, 0.11, 0.035]
    mass_kg: 0.1
    friction: 0.6
    volume_m3: 0.000215136833
    inertia_kg_m2: [0.0001427186, 0.0005505775000000001, 0.0006726487, 0, 0, 0]
    parts: 14
    files:
      visual: "ice_cube_tray/visual.obj"
      collision: ["ice_cube_tray/collision_00.obj", "ice_cube_tray/collision_01.obj", "ice_cube_tray/collision_02.obj", "ice_cube_tray/collision_03.obj", "ice_cube_tray/collision_04.obj", "ice_cube_tray/collision_05.obj", "ice_cube_tray/collision_06.obj", "ice_cube_tray/collision_07.obj", "ice_cube_tray/collision_08.obj", "ice_cube_tray/collision_09.obj", "ice_cube_tray/collision_10.obj", "ice_cube_tray/collision_11.obj", "ice_cube_tray/collision_12.obj", "ice_cube_tray/collision_13.obj"]
  - name: measuring_spoons
    category: arc2017
    stands_for: "Nested stainless measuring spoons on a ring"
    dimensions_m: [0.1595197, 0.0490392, 0.016]
    mass_kg: 0.05
    friction: 0.5
    volume_m3: 2.7957794e-05
    inertia_kg_m2: [5.4653e-06, 0.0001056216, 0.0001092006, 0, -1.1185e-06, 0]
    parts: 6
    files:
      visual: "measuring_spoons/visual.obj"
      collision: ["measuring_spoons/collision_00.obj", "measuring_spoons/collision_01.obj", "measuring_spoons/collision_02.obj", "measuring_spoons/collision_03.obj", "measuring_spoons/collision_04.obj", "measuring_spoons/collision_05.obj"]
  - name: mouse_trap
    category: arc2017
    stands_for: "Victor wooden snap mouse trap"
    dimensions_m: [0.099, 0.048, 0.0202955]
    mass_kg: 0.03
    friction: 0.8
    volume_m3: 5.5927503e-05
    inertia_kg_m2: [5.77763e-06, 2.288277e-05, 2.7753299999999997e-05, 0, -3.8413e-07, 0]
    parts: 6
    files:
      visual: "mouse_trap/visual.obj"
      collision: ["mouse_trap/collision_00.obj", "mouse_trap/collision_01.obj", "mouse_trap/collision_02.obj", "mouse_trap/collision_03.obj", "mouse_trap/collision_04.obj", "mouse_trap/collision_05.obj"]
  - name: pie_plates
    category: arc2017
    stands_for: "Reynolds 9 in aluminium pie pans, stack of 3"
    dimensions_m: [0.2288924, 0.2288924, 0.032]
    mass_kg: 0.08
    friction: 0.5
    volume_m3: 0.000116873096
    inertia_kg_m2: [0.00026345350000000003, 0.00026345350000000003, 0.0005109289, 0, 0, 0]
    parts: 16
    files:
      visual: "pie_plates/visual.obj"
      collision: ["pie_plates/collision_00.obj", "pie_plates/collision_01.obj", "pie_plates/collision_02.obj", "pie_plates/collision_03.obj", "pie_plates/collision_04.obj", "pie_plates/collision_05.obj", "pie_plates/collision_06.obj", "pie_plates/collision_07.obj", "pie_plates/collision_08.obj", "pie_plates/collision_09.obj", "pie_plates/collision_10.obj", "pie_plates/collision_11.obj", "pie_plates/collision_12.obj", "pie_plates/collision_13.obj", "pie_plates/collision_14.obj", "pie_plates/collision_15.obj"]
  - name: plastic_wine_glass
    category: arc2017
    stands_for: "Plastic stemmed wine glass"
    dimensions_m: [0.0755836, 0.076, 0.155]
    mass_kg: 0.05
    friction: 0.5
    volume_m3: 0.000111637011
    inertia_kg_m2: [0.0001072135, 0.0001072135, 3.757e-05, 0, 0, 0]
    parts: 16
    files:
      visual: "plastic_wine_glass/visual.obj"
      collision: ["plastic_wine_glass/collision_00.obj", "plastic_wine_glass/collision_01.obj", "plastic_wine_glass/collision_02.obj", "plastic_wine_glass/collision_03.obj", "plastic_wine_glass/collision_04.obj", "plastic_wine_glass/collision_05.obj", "plastic_wine_glass/collision_06.obj", "plastic_wine_glass/collision_07.obj", "plastic_wine_glass/collision_08.obj", "plastic_wine_glass/collision_09.obj", "plastic_wine_glass/collision_10.obj", "plastic_wine_glass/collision_11.obj", "plastic_wine_glass/collision_12.obj", "plastic_wine_glass/collision_13.obj", "plastic_wine_glass/collision_14.obj", "plastic_wine_glass/collision_15.obj"]
  - name: epsom_salt_box
    category: arc2017
    stands_for: "Epsom salt carton, 1 lb"
    dimensions_m: [0.14, 0.065, 0.19]
    mass_kg: 0.5
    friction: 0.7
    volume_m3: 0.001722034
    inertia_kg_m2: [0.00167313, 0.002310795, 0.000987592, 0, 0, 0]
    parts: 4
    files:
      visual: "epsom_salt_box/visual.obj"
      collision: ["epsom_salt_box/collision_00.obj", "epsom_salt_box/collision_01.obj", "epsom_salt_box/collision_02.obj", "epsom_salt_box/collision_03.obj"]
  - name: deodorant_stick
    category: arc2017
    stands_for: "Speed Stick deodorant, 85 g"
    dimensions_m: [0.071384, 0.0392612, 0.135]
    mass_kg: 0.1
    friction: 0.6
    volume_m3: 0.000289750268
    inertia_kg_m2: [0.00015311290000000002, 0.00017505370000000001, 4.09718e-05, 0, 0, 0]
    parts: 4
    files:
      visual: "deodorant_stick/visual.obj"
      collision: ["deodorant_stick/collision_00.obj", "deodorant_stick/collision_01.obj", "deodorant_stick/collision_02.obj", "deodorant_stick/collision_03.obj"]
  - name: sponge_pack
    category: arc2017
    stands_for: "Scotch-Brite scrub sponges, 3-pack"
    dimensions_m: [0.15, 0.11, 0.045]
    mass_kg: 0.06
    friction: 0.9
    volume_m3: 0.000727916667
    inertia_kg_m2: [6.8979e-05, 0.000120309, 0.00016957970000000002, 0, 0, 0]
    parts: 4
    files:
      visual: "sponge_pack/visual.obj"
      collision: ["sponge_pack/collision_00.obj", "sponge_pack/collision_01.obj", "sponge_pack/collision_02.obj", "sponge_pack/collision_03.obj"]
  - name: spray_bottle
    category: arc2017
    stands_for: "Windex glass cleaner spray bottle, 26 oz"
    dimensions_m: [0.1025, 0.06, 0.244]
    mass_kg: 0.85
    friction: 0.6
    volume_m3: 0.001055042069
    inertia_kg_m2: [0.0033575870000000004, 0.003774874, 0.000838933, 0, -0.00016219000000000002, 0]
    parts: 7
    files:
      visual: "spray_bottle/visual.obj"
      collision: ["spray_bottle/collision_00.obj", "spray_bottle/collision_01.obj", "spray_bottle/collision_02.obj", "spray_bottle/collision_03.obj", "spray_bottle/collision_04.obj", "spray_bottle/collision_05.obj", "spray_bottle/collision_06.obj"]
  - name: foil_roll
    category: arc2017
    stands_for: "Reynolds Wrap aluminium foil, 75 sq ft box"
    dimensions_m: [0.298, 0.052, 0.052]
    mass_kg: 0.45
    friction: 0.6
    volume_m3: 0.000802618667
    inertia_kg_m2: [0.00020151200000000002, 0.003424444, 0.003424444, 0, 0, 0]
    parts: 4
    files:
      visual: "foil_roll/visual.obj"
      collision: ["foil_roll/collision_00.obj", "foil_roll/collision_01.obj", "foil_roll/collision_02.obj", "foil_roll/collision_03.obj"]
  - name: baby_wipes_pack
    category: arc2017
    stands_for: "Burt's Bees baby wipes soft pack, 72 ct"
    dimensions_m: [0.19, 0.115, 0.07]
    mass_kg: 0.5
    friction: 0.8
    volume_m3: 0.001317604
    inertia_kg_m2: [0.0006456690000000001, 0.0015147700000000001, 0.001808574, 0, 0, 0]
    parts: 4
    files:
      visual: "baby_wipes_pack/visual.obj"
      collision: ["baby_wipes_pack/collision_00.obj", "baby_wipes_pack/collision_01.obj", "baby_wipes_pack/collision_02.obj", "baby_wipes_pack/collision_03.obj"]
  - name: brush
    category: household
    stands_for: "Wooden scrub brush"
    dimensions_m: [0.17, 0.06, 0.046]
    mass_kg: 0.15
    friction: 0.8
    volume_m3: 0.000388357333
    inertia_kg_m2: [6.02029e-05, 0.000338168, 0.0003482887, 0, 0, 0]
    parts: 5
    files:
      visual: "brush/visual.obj"
      collision: ["brush/collision_00.obj", "brush/collision_01.obj", "brush/collision_02.obj", "brush/collision_03.obj", "brush/collision_04.obj"]
  - name: headphones
    category: household
    stands_for: "Over-ear headphones, lying flat"
    dimensions_m: [0.185, 0.1275463, 0.0784628]
    mass_kg: 0.25
    friction: 0.7
    volume_m3: 0.000381505163
    inertia_kg_m2: [0.00026902, 0.0014253830000000001, 0.0015252330000000002, 0, 0, -1.207e-06]
    parts: 9
    files:
      visual: "headphones/visual.obj"
      collision: ["headphones/collision_00.obj", "headphones/collision_01.obj", "headphones/collision_02.obj", "headphones/collision_03.obj", "headphones/collision_04.obj", "headphones/collision_05.obj", "headphones/collision_06.obj", "headphones/collision_07.obj", "headphones/collision_08.obj"]
  - name: hand_drill
    category: household
    stands_for: "Cordless hand drill with battery"
    dimensions_m: [0.219, 0.075, 0.2213851]
    mass_kg: 1.3
    friction: 0.8
    volume_m3: 0.00106145551
    inertia_kg_m2: [0.00764527, 0.01024452, 0.0033053, 0, -0.00205188, 0]
    parts: 7
    files:
      visual: "hand_drill/visual.obj"
      collision: ["hand_drill/collision_00.obj", "hand_drill/collision_01.obj", "hand_drill/collision_02.obj", "hand_drill/collision_03.obj", "hand_drill/collision_04.obj", "hand_drill/collision_05.obj", "hand_drill/collision_06.obj"]
  - name: stapler
    category: office
    stands_for: "Swingline 747 desktop stapler"
    dimensions_m: [0.2, 0.045, 0.057]
    mass_kg: 0.6
    friction: 0.6
    volume_m3: 0.000330619333
    inertia_kg_m2: [0.000247507, 0.002040927, 0.001928594, 0, 2.425e-06, 0]
    parts: 6
    files:
      visual: "stapler/visual.obj"
      collision: ["stapler/collision_00.obj", "stapler/collision_01.obj", "stapler/collision_02.obj", "stapler/collision_03.obj", "stapler/collision_04.obj", "stapler/collision_05.obj"]
  - name: mug
    category: household
    stands_for: "Ceramic coffee mug, 11 oz"
    dimensions_m: [0.1078949, 0.0816052, 0.096]
    mass_kg: 0.35
    friction: 0.7
    volume_m3: 0.000150003049
    inertia_kg_m2: [0.0005274282, 0.000583611, 0.00047490680000000004, 2e-10, -1.22581e-05, 3e-10]
    parts: 16
    files:
      visual: "mug/visual.obj"
      collision: ["mug/collision_00.obj", "mug/collision_01.obj", "mug/collision_02.obj", "mug/collision_03.obj", "mug/collision_04.obj", "mug/collision_05.obj", "mug/collision_06.obj", "mug/collision_07.obj", "mug/collision_08.obj", "mug/collision_09.obj", "mug/collision_10.obj", "mug/collision_11.obj", "mug/collision_12.obj", "mug/collision_13.obj", "mug/collision_14.obj", "mug/collision_15.obj"]
  - name: tape_dispenser
    category: office
    stands_for: "Scotch C-38 weighted tape dispenser"
    dimensions_m: [0.15, 0.06, 0.0945691]
    mass_kg: 0.5
    friction: 0.9
    volume_m3: 0.000439563742
    inertia_kg_m2: [0.000379682, 0.0010161690000000001, 0.000819584, 0, -1.9885e-05, 0]
    parts: 6
    files:
      visual: "tape_dispenser/visual.obj"
      collision: ["tape_dispenser/collision_00.obj", "tape_dispenser/collision_01.obj", "tape_dispenser/collision_02.obj", "tape_dispenser/collision_03.obj", "tape_dispenser/collision_04.obj", "tape_dispenser/collision_05.obj"]
  - name: marker
    category: office
    stands_for: "Expo chisel-tip dry-erase marker"
    dimensions_m: [0.136, 0.015706, 0.015706]
    mass_kg: 0.016
    friction: 0.6
    volume_m3: 2.6168657e-05
    inertia_kg_m2: [4.9773e-07, 2.3281319999999998e-05, 2.3281319999999998e-05, 0, 0, 0]
    parts: 4
    files:
      visual: "marker/visual.obj"
      collision: ["marker/collision_00.obj", "marker/collision_01.obj", "marker/collision_02.obj", "marker/collision_03.obj"]
  - name: calculator
    category: office
    stands_for: "Casio desktop calculator"
    dimensions_m: [0.165, 0.085, 0.02]
    mass_kg: 0.15
    friction: 0.8
    volume_m3: 0.000272201333
    inertia_kg_m2: [9.177230000000001e-05, 0.0003379487, 0.0004200807, 0, 0, 0]
    parts: 4
    files:
      visual: "calculator/visual.obj"
      collision: ["calculator/collision_00.obj", "calculator/collision_01.obj", "calculator/collision_02.obj", "calculator/collision_03.obj"]
  - name: banana
    category: household
    stands_for: "Banana, medium"
    dimensions_m: [0.155831, 0.0449071, 0.0340993]
    mass_kg: 0.12
    friction: 0.7
    volume_m3: 8.1318632e-05
    inertia_kg_m2: [1.47203e-05, 0.0001224876, 0.0001226365, -7.51e-08, -2.22e-08, 3.467e-07]
    parts: 5
    files:
      visual: "banana/visual.obj"
      collision: ["banana/collision_00.obj", "banana/collision_01.obj", "banana/collision_02.obj", "banana/collision_03.obj", "banana/collision_04.obj"]
  - name: spray_can
    category: household
    stands_for: "Aerosol spray can, 400 ml"
    dimensions_m: [0.0654354, 0.0654354, 0.2]
    mass_kg: 0.4
    friction: 0.5
    volume_m3: 0.000622203502
    inertia_kg_m2: [0.001282093, 0.001282093, 0.000205021, 0, 0, 0]
    parts: 5
    files:
      visual: "spray_can/visual.obj"
      collision: ["spray_can/collision_00.obj", "spray_can/collision_01.obj", "spray_can/collision_02.obj", "spray_can/collision_03.obj", "spray_can/collision_04.obj"]
  - name: screwdriver
    category: household
    stands_for: "Phillips screwdriver, 6 in shaft"
    dimensions_m: [0.209, 0.03, 0.0259808]
    mass_kg: 0.1
    friction: 0.7
    volume_m3: 5.9150449e-05
    inertia_kg_m2: [8.4978e-06, 0.0001477776, 0.0001477775, 0, 0, 0]
    parts: 5
    files:
      visual: "screwdriver/visual.obj"
      collision: ["screwdriver/collision_00.obj", "screwdriver/collision_01.obj", "screwdriver/collision_02.obj", "screwdriver/collision_03.obj", "screwdriver/collision_04.obj"]
  - name: toy_car
    category: household
    stands_for: "Die-cast toy car, 1:24"
    dimensions_m: [0.12, 0.058, 0.047]
    mass_kg: 0.15
    friction: 0.8
    volume_m3: 0.000183365338
    inertia_kg_m2: [4.89147e-05, 0.0001681822, 0.00018515910000000001, 0, 5.0789e-06, 0]
    parts: 9
    files:
      visual: "toy_car/visual.obj"
      collision: ["toy_car/collision_00.obj", "toy_car/collision_01.obj", "toy_car/collision_02.obj", "toy_car/collision_03.obj", "toy_car/collision_04.obj", "toy_car/collision_05.obj", "toy_car/collision_06.obj", "toy_car/collision_07.obj", "toy_car/collision_08.obj"]
  - name: coffee_can
    category: household
    stands_for: "Folgers ground coffee steel can, 11.3 oz"
    dimensions_m: [0.0995184, 0.0995184, 0.14]
    mass_kg: 0.4
    friction: 0.6
    volume_m3: 0.001089752292
    inertia_kg_m2: [0.000897993, 0.000897993, 0.0004956402000000001, 0, 0, 0]
    parts: 4
    files:
      visual: "coffee_can/visual.obj"
      collision: ["coffee_can/collision_00.obj", "coffee_can/collision_01.obj", "coffee_can/collision_02.obj", "coffee_can/collision_03.obj"]
  - name: tissue_box
    category: household
    stands_for: "Kleenex slim tissue box, 120 sheets"
    dimensions_m: [0.22, 0.115, 0.075]
    mass_kg: 0.15
    friction: 0.7
    volume_m3: 0.001884721333
    inertia_kg_m2: [0.0002334444, 0.0006710677, 0.0007652747, 0, 0, 0]
    parts: 4
    files:
      visual: "tissue_box/visual.obj"
      collision: ["tissue_box/collision_00.obj", "tissue_box/collision_01.obj", "tissue_box/collision_02.obj", "tissue_box/collision_03.obj"]
  - name: plastic_cup
    category: household
    stands_for: "Plastic drinking tumbler, 16 oz"
    dimensions_m: [0.0895666, 0.0895666, 0.12]
    mass_kg: 0.05
    friction: 0.6
    volume_m3: 8.6535495e-05
    inertia_kg_m2: [0.0001023613, 0.0001023613, 6.233350000000001e-05, 0, 0, 0]
    parts: 14
    files:
      visual: "plastic_cup/visual.obj"
      collision: ["plastic_cup/collision_00.obj", "plastic_cup/collision_01.obj", "plastic_cup/collision_02.obj", "plastic_cup/collision_03.obj", "plastic_cup/collision_04.obj", "plastic_cup/collision_05.obj", "plastic_cup/collision_06.obj", "plastic_cup/collision_07.obj", "plastic_cup/collision_08.obj", "plastic_cup/collision_09.obj", "plastic_cup/collision_10.obj", "plastic_cup/collision_11.obj", "plastic_cup/collision_12.obj", "plastic_cup/collision_13.obj"]
