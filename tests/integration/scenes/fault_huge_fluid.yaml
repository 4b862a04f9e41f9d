# A mistyped spacing: 1e-7 m in a 0.4 m tank is about 10^13 particles.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.4, 0.3]}
fluid:
  executable: isph
  particle_spacing: 1.0e-7
  regions:
    - {min: [0, 0], max: [0.1, 0.2]}
output: {progress: off}
