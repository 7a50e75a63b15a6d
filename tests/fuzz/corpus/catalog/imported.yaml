objects:
  - name: my_part
    category: user
    stands_for: "a bracket from the line"
    dimensions_m: [0.06, 0.04, 0.02]
    mass_kg: 0.05
    friction: 0.6
    volume_m3: 0.000024
    inertia_kg_m2: [1.2e-05, 2.1e-05, 3.0e-05, 0, 0, 0]
    parts: 2
    files:
      visual: "my_part/visual.obj"
      collision: ["my_part/collision_00.obj", "my_part/collision_01.obj"]
    source_sha256: 0f343b0931126a20f133d67c2b018a3b5d0c4b2e6f1e5a6c5d8f7e6a1b2c3d4e
    note: "not watertight: volume from the hull"
