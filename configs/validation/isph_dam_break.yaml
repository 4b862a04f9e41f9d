# Collapse of a water column a = 0.1 m wide and 2a high against Martin & Moyce (1952), 2D,
# dx = a/20 (800 fluid particles). validation.fluid.DamBreakFront: the surge front x/a against
# T = t sqrt(2 g / a) within 10 % for T in [1, 3] (docs/validation.md reports the error).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.28, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.6, 0.3]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.2]}
output: {frame_interval: 0.01}
