# The solid exits at step 3, long before the first checkpoint (at 0.5 s).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 0.001}
fluid:
  executable: mock_fluid
solid:
  executable: mock_solid
  arguments: [--exit-at-step, "3"]
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 10}
output: {progress: off}
checkpoint: {interval: 0.5}
