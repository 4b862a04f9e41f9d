# Parallel scheme: at step 3 the fluid hangs and the solid exits; cosim waits on the fluid
# first, and must notice the solid's death at once rather than after coupling.timeout (30 s).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 0.001}
fluid:
  executable: mock_fluid
  arguments: [--hang-at-step, "3"]
solid:
  executable: mock_solid
  arguments: [--exit-at-step, "3"]
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {scheme: parallel, timeout: 30}
output: {progress: off}
checkpoint: {interval: 0.002}
