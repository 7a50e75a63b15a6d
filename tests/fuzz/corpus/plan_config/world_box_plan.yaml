# A world box 1 cm inside the bin's inner faces, 3 cm under its floor to 30 cm above it.
roi:
  box: {min: [0.26, -0.29, -0.0295], max: [0.64, 0.29, 0.3005]}
top_n: 5
