# The fluid partner's fuzzing scene: small enough that a restart costs milliseconds.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
fluid:
  executable: isph
  particle_spacing: 0.01
  regions:
    - {min: [0, 0], max: [0.05, 0.05]}
