# A small funnel of fixed boxes draining glass beads onto a row of fixed beads (the set-up of
# configs/validation/dem_pile.yaml, shrunk), run by the real DEM partner: fixed boxes and fixed
# particles must survive a restart bit for bit.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.06, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.06, 0.06]}
  boxes:
    - {min: [0.015, 0.0], max: [0.045, 0.005]}
    - {min: [0.018, 0.030], max: [0.024, 0.032]}
    - {min: [0.036, 0.030], max: [0.042, 0.032]}
solid:
  executable: dem
  fill:
    - {min: [0.015, 0.005], max: [0.045, 0.008], diameter: 2.7e-3, density: 2500, fixed: true}
    - {min: [0.018, 0.032], max: [0.042, 0.05], arrangement: random, count: 30,
       diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, seed: 3}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.02, progress: off}
checkpoint: {interval: 0.02}
