# Hard case: isolated fluid particles and a thin splash with nearly empty kernels. A still pool
# 3 cm deep; above it a lone particle (a droplet) and a sheet one particle thick thrown sideways
# at 0.5 m/s. Nothing may become NaN, the droplet must fall freely (no neighbours, no pressure),
# and the pool's volume must hold when they land.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.2, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.2]}
fluid:
  executable: isph
  particle_spacing: 0.0025
  regions:
    - {min: [0, 0], max: [0.1, 0.03]}
    - {min: [0.02375, 0.14875], max: [0.02625, 0.15125]}
    - {min: [0.05, 0.12], max: [0.08, 0.1225], velocity: [0.5, 0]}
