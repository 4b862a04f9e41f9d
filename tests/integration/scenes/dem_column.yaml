# A small dry column of glass beads released by a rising gate, run by the real DEM partner.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.05, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.08, 0.05]}
  gate: {min: [0.02, 0.0], max: [0.022, 0.04], velocity: [0, 0.68], start_time: 0.01}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.02, 0.03], diameter: 2.7e-3, density: 2500, velocity_jitter: 0.01}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.01, progress: off}
checkpoint: {interval: 0.02}
