# A lone particle thrown at 0.5 m/s falls and passes fluid.max_speed = 0.6 m/s at t = 0.034 s:
# isph must stop naming the particle, its speed and the bound, with a state dump, and cosim
# must keep the checkpoint of t = 0.02 s.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.2, 0.3]}
fluid:
  executable: isph
  particle_spacing: 0.01
  max_speed: 0.6
  regions:
    - {min: [0, 0], max: [0.2, 0.05]}
    - {min: [0.05, 0.25], max: [0.06, 0.26], velocity: [0.5, 0]}
output: {frame_interval: 0.02, progress: off}
checkpoint: {interval: 0.02}
