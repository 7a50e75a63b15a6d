# binpick object catalogue (see include/binpick/objects/catalog.hpp)
objects:
  - name: c0_d0_bar_easy
    category: graded
    stands_for: "graded set: a bar, wide easy grip, 45 x 40 mm section"
    dimensions_m: [0.13, 0.045, 0.04]
    mass_kg: 0.15
    friction: 0.9
    volume_m3: 0.000232322667
    inertia_kg_m2: [4.4839600000000003e-05, 0.0002299156, 0.0002351769, 0, 0, 0]
    parts: 4
    files:
      visual: "c0_d0_bar_easy/visual.obj"
      collision: ["c0_d0_bar_easy/collision_00.obj", "c0_d0_bar_easy/collision_01.obj", "c0_d0_bar_easy/collision_02.obj", "c0_d0_bar_easy/collision_03.obj"]
    note: "grid cell: complexity 0 (bar), difficulty 0 (easy)"
  - name: c1_d0_lshape_easy
    category: graded
    stands_for: "graded set: an L shape, wide easy grip, 45 x 40 mm section"
    dimensions_m: [0.13, 0.069, 0.064]
    mass_kg: 0.15
    friction: 0.9
    volume_m3: 0.000311573333
    inertia_kg_m2: [7.73435e-05, 0.0002681569, 0.0002694121, 0, -2.83031e-05, 0]
    parts: 5
    files:
      visual: "c1_d0_lshape_easy/visual.obj"
      collision: ["c1_d0_lshape_easy/collision_00.obj", "c1_d0_lshape_easy/collision_01.obj", "c1_d0_lshape_easy/collision_02.obj", "c1_d0_lshape_easy/collision_03.obj", "c1_d0_lshape_easy/collision_04.obj"]
    note: "grid cell: complexity 1 (lshape), difficulty 0 (easy)"
  - name: c2_d0_dumbbell_easy
    category: graded
    stands_for: "graded set: a dumbbell, wide easy grip, 45 x 40 mm section"
    dimensions_m: [0.13, 0.069, 0.064]
    mass_kg: 0.15
    friction: 0.9
    volume_m3: 0.000390824
    inertia_kg_m2: [9.30341e-05, 0.0003256153, 0.0003281203, 0, 0, 0]
    parts: 6
    files:
      visual: "c2_d0_dumbbell_easy/visual.obj"
      collision: ["c2_d0_dumbbell_easy/collision_00.obj", "c2_d0_dumbbell_easy/collision_01.obj", "c2_d0_dumbbell_easy/collision_02.obj", "c2_d0_dumbbell_easy/collision_03.obj", "c2_d0_dumbbell_easy/collision_04.obj", "c2_d0_dumbbell_easy/collision_05.obj"]
    note: "grid cell: complexity 2 (dumbbell), difficulty 0 (easy)"
  - name: c3_d0_comb_easy
    category: graded
    stands_for: "graded set: a comb, wide easy grip, 45 x 40 mm section"
    dimensions_m: [0.13, 0.075, 0.07]
    mass_kg: 0.15
    friction: 0.9
    volume_m3: 0.000396752
    inertia_kg_m2: [8.71358e-05, 0.00024913480000000003, 0.0002477269, 0, 0, 0]
    parts: 9
    files:
      visual: "c3_d0_comb_easy/visual.obj"
      collision: ["c3_d0_comb_easy/collision_00.obj", "c3_d0_comb_easy/collision_01.obj", "c3_d0_comb_easy/collision_02.obj", "c3_d0_comb_easy/collision_03.obj", "c3_d0_comb_easy/collision_04.obj", "c3_d0_comb_easy/collision_05.obj", "c3_d0_comb_easy/collision_06.obj", "c3_d0_comb_easy/collision_07.obj", "c3_d0_comb_easy/collision_08.obj"]
    note: "grid cell: complexity 3 (comb), difficulty 0 (easy)"
  - name: c4_d0_arc_easy
    category: graded
    stands_for: "graded set: an arc, wide easy grip, 45 x 40 mm section"
    dimensions_m: [0.175463, 0.0913502, 0.04]
    mass_kg: 0.15
    friction: 0.9
    volume_m3: 0.000401292575
    inertia_kg_m2: [9.25981e-05, 0.00035091960000000003, 0.0004045307, 0, 0, 0]
    parts: 15
    files:
      visual: "c4_d0_arc_easy/visual.obj"
      collision: ["c4_d0_arc_easy/collision_00.obj", "c4_d0_arc_easy/collision_01.obj", "c4_d0_arc_easy/collision_02.obj", "c4_d0_arc_easy/collision_03.obj", "c4_d0_arc_easy/collision_04.obj", "c4_d0_arc_easy/collision_05.obj", "c4_d0_arc_easy/collision_06.obj", "c4_d0_arc_easy/collision_07.obj", "c4_d0_arc_easy/collision_08.obj", "c4_d0_arc_easy/collision_09.obj", "c4_d0_arc_easy/collision_10.obj", "c4_d0_arc_easy/collision_11.obj", "c4_d0_arc_easy/collision_12.obj", "c4_d0_arc_easy/collision_13.obj", "c4_d0_arc_easy/collision_14.obj"]
    note: "grid cell: complexity 4 (arc), difficulty 0 (easy)"
  - name: c0_d1_bar_narrow
    category: graded
    stands_for: "graded set: a bar, narrow grip, 28 x 27 mm section"
    dimensions_m: [0.12, 0.028, 0.027]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 8.9362667e-05
    inertia_kg_m2: [7.399499999999999e-06, 7.494624e-05, 7.521534e-05, 0, 0, 0]
    parts: 4
    files:
      visual: "c0_d1_bar_narrow/visual.obj"
      collision: ["c0_d1_bar_narrow/collision_00.obj", "c0_d1_bar_narrow/collision_01.obj", "c0_d1_bar_narrow/collision_02.obj", "c0_d1_bar_narrow/collision_03.obj"]
    note: "grid cell: complexity 0 (bar), difficulty 1 (narrow)"
  - name: c1_d1_lshape_narrow
    category: graded
    stands_for: "graded set: an L shape, narrow grip, 28 x 27 mm section"
    dimensions_m: [0.12, 0.052, 0.051]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 0.000146209333
    inertia_kg_m2: [1.9613069999999998e-05, 8.481556999999999e-05, 8.306584e-05, 0, -1.065082e-05, 0]
    parts: 5
    files:
      visual: "c1_d1_lshape_narrow/visual.obj"
      collision: ["c1_d1_lshape_narrow/collision_00.obj", "c1_d1_lshape_narrow/collision_01.obj", "c1_d1_lshape_narrow/collision_02.obj", "c1_d1_lshape_narrow/collision_03.obj", "c1_d1_lshape_narrow/collision_04.obj"]
    note: "grid cell: complexity 1 (lshape), difficulty 1 (narrow)"
  - name: c2_d1_dumbbell_narrow
    category: graded
    stands_for: "graded set: a dumbbell, narrow grip, 28 x 27 mm section"
    dimensions_m: [0.12, 0.052, 0.051]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 0.000203056
    inertia_kg_m2: [2.34081e-05, 0.00011392390000000001, 0.0001128657, 0, 0, 0]
    parts: 6
    files:
      visual: "c2_d1_dumbbell_narrow/visual.obj"
      collision: ["c2_d1_dumbbell_narrow/collision_00.obj", "c2_d1_dumbbell_narrow/collision_01.obj", "c2_d1_dumbbell_narrow/collision_02.obj", "c2_d1_dumbbell_narrow/collision_03.obj", "c2_d1_dumbbell_narrow/collision_04.obj", "c2_d1_dumbbell_narrow/collision_05.obj"]
    note: "grid cell: complexity 2 (dumbbell), difficulty 1 (narrow)"
  - name: c3_d1_comb_narrow
    category: graded
    stands_for: "graded set: a comb, narrow grip, 28 x 27 mm section"
    dimensions_m: [0.12, 0.058, 0.057]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 0.00019174
    inertia_kg_m2: [2.3786899999999998e-05, 8.27102e-05, 7.977478e-05, 0, 0, 0]
    parts: 9
    files:
      visual: "c3_d1_comb_narrow/visual.obj"
      collision: ["c3_d1_comb_narrow/collision_00.obj", "c3_d1_comb_narrow/collision_01.obj", "c3_d1_comb_narrow/collision_02.obj", "c3_d1_comb_narrow/collision_03.obj", "c3_d1_comb_narrow/collision_04.obj", "c3_d1_comb_narrow/collision_05.obj", "c3_d1_comb_narrow/collision_06.obj", "c3_d1_comb_narrow/collision_07.obj", "c3_d1_comb_narrow/collision_08.obj"]
    note: "grid cell: complexity 3 (comb), difficulty 1 (narrow)"
  - name: c4_d1_arc_narrow
    category: graded
    stands_for: "graded set: an arc, narrow grip, 28 x 27 mm section"
    dimensions_m: [0.148523, 0.0767746, 0.027]
    mass_kg: 0.06
    friction: 0.8
    volume_m3: 0.000154178498
    inertia_kg_m2: [2.6068000000000002e-05, 0.0001141112, 0.000133203, 0, 0, 0]
    parts: 15
    files:
      visual: "c4_d1_arc_narrow/visual.obj"
      collision: ["c4_d1_arc_narrow/collision_00.obj", "c4_d1_arc_narrow/collision_01.obj", "c4_d1_arc_narrow/collision_02.obj", "c4_d1_arc_narrow/collision_03.obj", "c4_d1_arc_narrow/collision_04.obj", "c4_d1_arc_narrow/collision_05.obj", "c4_d1_arc_narrow/collision_06.obj", "c4_d1_arc_narrow/collision_07.obj", "c4_d1_arc_narrow/collision_08.obj", "c4_d1_arc_narrow/collision_09.obj", "c4_d1_arc_narrow/collision_10.obj", "c4_d1_arc_narrow/collision_11.obj", "c4_d1_arc_narrow/collision_12.obj", "c4_d1_arc_narrow/collision_13.obj", "c4_d1_arc_narrow/collision_14.obj"]
    note: "grid cell: complexity 4 (arc), difficulty 1 (narrow)"
  - name: c0_d2_bar_thin
    category: graded
    stands_for: "graded set: a bar, thin, 60 x 14 mm section (below the 25 mm depth margin)"
    dimensions_m: [0.12, 0.06, 0.014]
    mass_kg: 0.08
    friction: 0.8
    volume_m3: 9.9290667e-05
    inertia_kg_m2: [2.48148e-05, 9.625270000000001e-05, 0.0001185081, 0, 0, 0]
    parts: 4
    files:
      visual: "c0_d2_bar_thin/visual.obj"
      collision: ["c0_d2_bar_thin/collision_00.obj", "c0_d2_bar_thin/collision_01.obj", "c0_d2_bar_thin/collision_02.obj", "c0_d2_bar_thin/collision_03.obj"]
    note: "grid cell: complexity 0 (bar), difficulty 2 (thin)"
  - name: c1_d2_lshape_thin
    category: graded
    stands_for: "graded set: an L shape, thin, 60 x 14 mm section (below the 25 mm depth margin)"
    dimensions_m: [0.12, 0.084, 0.038]
    mass_kg: 0.08
    friction: 0.8
    volume_m3: 0.000169749333
    inertia_kg_m2: [4.50462e-05, 0.00010595010000000001, 0.0001336296, 0, -1.4093e-05, 0]
    parts: 5
    files:
      visual: "c1_d2_lshape_thin/visual.obj"
      collision: ["c1_d2_lshape_thin/collision_00.obj", "c1_d2_lshape_thin/collision_01.obj", "c1_d2_lshape_thin/collision_02.obj", "c1_d2_lshape_thin/collision_03.obj", "c1_d2_lshape_thin/collision_04.obj"]
    note: "grid cell: complexity 1 (lshape), difficulty 2 (thin)"
  - name: c2_d2_dumbbell_thin
    category: graded
    stands_for: "graded set: a dumbbell, thin, 60 x 14 mm section (below the 25 mm depth margin)"
    dimensions_m: [0.12, 0.084, 0.038]
    mass_kg: 0.08
    friction: 0.8
    volume_m3: 0.000240208
    inertia_kg_m2: [5.13193e-05, 0.0001472144, 0.0001792256, 0, 0, 0]
    parts: 6
    files:
      visual: "c2_d2_dumbbell_thin/visual.obj"
      collision: ["c2_d2_dumbbell_thin/collision_00.obj", "c2_d2_dumbbell_thin/collision_01.obj", "c2_d2_dumbbell_thin/collision_02.obj", "c2_d2_dumbbell_thin/collision_03.obj", "c2_d2_dumbbell_thin/collision_04.obj", "c2_d2_dumbbell_thin/collision_05.obj"]
    note: "grid cell: complexity 2 (dumbbell), difficulty 2 (thin)"
  - name: c3_d2_comb_thin
    category: graded
    stands_for: "graded set: a comb, thin, 60 x 14 mm section (below the 25 mm depth margin)"
    dimensions_m: [0.12, 0.09, 0.044]
    mass_kg: 0.08
    friction: 0.8
    volume_m3: 0.00022192
    inertia_kg_m2: [5.14455e-05, 0.0001041611, 0.0001319578, 0, 0, 0]
    parts: 9
    files:
      visual: "c3_d2_comb_thin/visual.obj"
      collision: ["c3_d2_comb_thin/collision_00.obj", "c3_d2_comb_thin/collision_01.obj", "c3_d2_comb_thin/collision_02.obj", "c3_d2_comb_thin/collision_03.obj", "c3_d2_comb_thin/collision_04.obj", "c3_d2_comb_thin/collision_05.obj", "c3_d2_comb_thin/collision_06.obj", "c3_d2_comb_thin/collision_07.obj", "c3_d2_comb_thin/collision_08.obj"]
    note: "grid cell: complexity 3 (comb), difficulty 2 (thin)"
  - name: c4_d2_arc_thin
    category: graded
    stands_for: "graded set: an arc, thin, 60 x 14 mm section (below the 25 mm depth margin)"
    dimensions_m: [0.1802494, 0.0947261, 0.014]
    mass_kg: 0.08
    friction: 0.8
    volume_m3: 0.000170204486
    inertia_kg_m2: [4.0485700000000004e-05, 0.0001578769, 0.00019590580000000002, 0, 0, 0]
    parts: 15
    files:
      visual: "c4_d2_arc_thin/visual.obj"
      collision: ["c4_d2_arc_thin/collision_00.obj", "c4_d2_arc_thin/collision_01.obj", "c4_d2_arc_thin/collision_02.obj", "c4_d2_arc_thin/collision_03.obj", "c4_d2_arc_thin/collision_04.obj", "c4_d2_arc_thin/collision_05.obj", "c4_d2_arc_thin/collision_06.obj", "c4_d2_arc_thin/collision_07.obj", "c4_d2_arc_thin/collision_08.obj", "c4_d2_arc_thin/collision_09.obj", "c4_d2_arc_thin/collision_10.obj", "c4_d2_arc_thin/collision_11.obj", "c4_d2_arc_thin/collision_12.obj", "c4_d2_arc_thin/collision_13.obj", "c4_d2_arc_thin/collision_14.obj"]
    note: "grid cell: complexity 4 (arc), difficulty 2 (thin)"
  - name: c0_d3_bar_round
    category: graded
    stands_for: "graded set: a bar, round, a 55 mm cylinder, friction 0.5"
    dimensions_m: [0.13, 0.0545294, 0.0545294]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000304674655
    inertia_kg_m2: [7.46177e-05, 0.0003177807, 0.0003177807, 0, 0, 0]
    parts: 4
    files:
      visual: "c0_d3_bar_round/visual.obj"
      collision: ["c0_d3_bar_round/collision_00.obj", "c0_d3_bar_round/collision_01.obj", "c0_d3_bar_round/collision_02.obj", "c0_d3_bar_round/collision_03.obj"]
    note: "grid cell: complexity 0 (bar), difficulty 3 (round)"
  - name: c1_d3_lshape_round
    category: graded
    stands_for: "graded set: an L shape, round, a 55 mm cylinder, friction 0.5"
    dimensions_m: [0.13, 0.0783242, 0.0783242]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000380971341
    inertia_kg_m2: [0.000104413, 0.0003586674, 0.0003586674, 0, 0, 0]
    parts: 2
    files:
      visual: "c1_d3_lshape_round/visual.obj"
      collision: ["c1_d3_lshape_round/collision_00.obj", "c1_d3_lshape_round/collision_01.obj"]
    note: "grid cell: complexity 1 (lshape), difficulty 3 (round)"
  - name: c2_d3_dumbbell_round
    category: graded
    stands_for: "graded set: a dumbbell, round, a 55 mm cylinder, friction 0.5"
    dimensions_m: [0.13, 0.0783242, 0.0783242]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000457268027
    inertia_kg_m2: [0.0001242653, 0.00041889950000000004, 0.00041889950000000004, 0, 0, 0]
    parts: 3
    files:
      visual: "c2_d3_dumbbell_round/visual.obj"
      collision: ["c2_d3_dumbbell_round/collision_00.obj", "c2_d3_dumbbell_round/collision_01.obj", "c2_d3_dumbbell_round/collision_02.obj"]
    note: "grid cell: complexity 2 (dumbbell), difficulty 3 (round)"
  - name: c3_d3_comb_round
    category: graded
    stands_for: "graded set: a comb, round, a 55 mm cylinder, friction 0.5"
    dimensions_m: [0.13, 0.0842728, 0.0842728]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000481715911
    inertia_kg_m2: [0.0001109211, 0.0003293575, 0.0003293575, 0, 0, 0]
    parts: 6
    files:
      visual: "c3_d3_comb_round/visual.obj"
      collision: ["c3_d3_comb_round/collision_00.obj", "c3_d3_comb_round/collision_01.obj", "c3_d3_comb_round/collision_02.obj", "c3_d3_comb_round/collision_03.obj", "c3_d3_comb_round/collision_04.obj", "c3_d3_comb_round/collision_05.obj"]
    note: "grid cell: complexity 3 (comb), difficulty 3 (round)"
  - name: c4_d3_arc_round
    category: graded
    stands_for: "graded set: an arc, round, a 55 mm cylinder, friction 0.5"
    dimensions_m: [0.1843296, 0.0963722, 0.0539432]
    mass_kg: 0.2
    friction: 0.5
    volume_m3: 0.000520458236
    inertia_kg_m2: [0.0001355331, 0.0004799612, 0.0005428, 0, 0, 0]
    parts: 15
    files:
      visual: "c4_d3_arc_round/visual.obj"
      collision: ["c4_d3_arc_round/collision_00.obj", "c4_d3_arc_round/collision_01.obj", "c4_d3_arc_round/collision_02.obj", "c4_d3_arc_round/collision_03.obj", "c4_d3_arc_round/collision_04.obj", "c4_d3_arc_round/collision_05.obj", "c4_d3_arc_round/collision_06.obj", "c4_d3_arc_round/collision_07.obj", "c4_d3_arc_round/collision_08.obj", "c4_d3_arc_round/collision_09.obj", "c4_d3_arc_round/collision_10.obj", "c4_d3_arc_round/collision_11.obj", "c4_d3_arc_round/collision_12.obj", "c4_d3_arc_round/collision_13.obj", "c4_d3_arc_round/collision_14.obj"]
    note: "grid cell: complexity 4 (arc), difficulty 3 (round)"
  - name: c0_d4_bar_heavy
    category: graded
    stands_for: "graded set: a bar, heavy near the stroke, 76 x 50 mm section, 900 g"
    dimensions_m: [0.14, 0.076, 0.05]
    mass_kg: 0.9
    friction: 0.7
    volume_m3: 0.000529914667
    inertia_kg_m2: [0.000617311, 0.0016511980000000002, 0.0018957070000000002, 0, 0, 0]
    parts: 4
    files:
      visual: "c0_d4_bar_heavy/visual.obj"
      collision: ["c0_d4_bar_heavy/collision_00.obj", "c0_d4_bar_heavy/collision_01.obj", "c0_d4_bar_heavy/collision_02.obj", "c0_d4_bar_heavy/collision_03.obj"]
    note: "grid cell: complexity 0 (bar), difficulty 4 (heavy)"
  - name: c1_d4_lshape_heavy
    category: graded
    stands_for: "graded set: an L shape, heavy near the stroke, 76 x 50 mm section, 900 g"
    dimensions_m: [0.14, 0.1, 0.074]
    mass_kg: 0.9
    friction: 0.7
    volume_m3: 0.000640357333
    inertia_kg_m2: [0.000830454, 0.0018991750000000001, 0.002146461, 0, -0.00016943, 0]
    parts: 5
    files:
      visual: "c1_d4_lshape_heavy/visual.obj"
      collision: ["c1_d4_lshape_heavy/collision_00.obj", "c1_d4_lshape_heavy/collision_01.obj", "c1_d4_lshape_heavy/collision_02.obj", "c1_d4_lshape_heavy/collision_03.obj", "c1_d4_lshape_heavy/collision_04.obj"]
    note: "grid cell: complexity 1 (lshape), difficulty 4 (heavy)"
  - name: c2_d4_dumbbell_heavy
    category: graded
    stands_for: "graded set: a dumbbell, heavy near the stroke, 76 x 50 mm section, 900 g"
    dimensions_m: [0.14, 0.1, 0.074]
    mass_kg: 0.9
    friction: 0.7
    volume_m3: 0.0007508
    inertia_kg_m2: [0.000962404, 0.0021919960000000003, 0.002459726, 0, 0, 0]
    parts: 6
    files:
      visual: "c2_d4_dumbbell_heavy/visual.obj"
      collision: ["c2_d4_dumbbell_heavy/collision_00.obj", "c2_d4_dumbbell_heavy/collision_01.obj", "c2_d4_dumbbell_heavy/collision_02.obj", "c2_d4_dumbbell_heavy/collision_03.obj", "c2_d4_dumbbell_heavy/collision_04.obj", "c2_d4_dumbbell_heavy/collision_05.obj"]
    note: "grid cell: complexity 2 (dumbbell), difficulty 4 (heavy)"
  - name: c3_d4_comb_heavy
    category: graded
    stands_for: "graded set: a comb, heavy near the stroke, 76 x 50 mm section, 900 g"
    dimensions_m: [0.14, 0.106, 0.08]
    mass_kg: 0.9
    friction: 0.7
    volume_m3: 0.000798064
    inertia_kg_m2: [0.0008867990000000001, 0.001757082, 0.0019944190000000003, 0, 0, 0]
    parts: 9
    files:
      visual: "c3_d4_comb_heavy/visual.obj"
      collision: ["c3_d4_comb_heavy/collision_00.obj", "c3_d4_comb_heavy/collision_01.obj", "c3_d4_comb_heavy/collision_02.obj", "c3_d4_comb_heavy/collision_03.obj", "c3_d4_comb_heavy/collision_04.obj", "c3_d4_comb_heavy/collision_05.obj", "c3_d4_comb_heavy/collision_06.obj", "c3_d4_comb_heavy/collision_07.obj", "c3_d4_comb_heavy/collision_08.obj"]
    note: "grid cell: complexity 3 (comb), difficulty 4 (heavy)"
  - name: c4_d4_arc_heavy
    category: graded
    stands_for: "graded set: an arc, heavy near the stroke, 76 x 50 mm section, 900 g"
    dimensions_m: [0.216283, 0.1137796, 0.05]
    mass_kg: 0.9
    friction: 0.7
    volume_m3: 0.000913326985
    inertia_kg_m2: [0.000820616, 0.0026181660000000003, 0.003070391, 0, 0, 0]
    parts: 15
    files:
      visual: "c4_d4_arc_heavy/visual.obj"
      collision: ["c4_d4_arc_heavy/collision_00.obj", "c4_d4_arc_heavy/collision_01.obj", "c4_d4_arc_heavy/collision_02.obj", "c4_d4_arc_heavy/collision_03.obj", "c4_d4_arc_heavy/collision_04.obj", "c4_d4_arc_heavy/collision_05.obj", "c4_d4_arc_heavy/collision_06.obj", "c4_d4_arc_heavy/collision_07.obj", "c4_d4_arc_heavy/collision_08.obj", "c4_d4_arc_heavy/collision_09.obj", "c4_d4_arc_heavy/collision_10.obj", "c4_d4_arc_heavy/collision_11.obj", "c4_d4_arc_heavy/collision_12.obj", "c4_d4_arc_heavy/collision_13.obj", "c4_d4_arc_heavy/collision_14.obj"]
    note: "grid cell: complexity 4 (arc), difficulty 4 (heavy)"
