# A misspelt key in a built-in partner's section: cosim must refuse the scene, name file, line
# and key, and start nothing.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
fluid:
  executable: isph
  densty: 998
  particle_spacing: 0.01
  regions:
    - {min: [0, 0], max: [0.05, 0.05]}
