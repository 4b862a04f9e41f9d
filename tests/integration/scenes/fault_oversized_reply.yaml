# At step 3 the fluid answers with a 2 MB message, above coupling.max_message_bytes (1 MB).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 0.001}
fluid:
  executable: mock_fluid
  arguments: [--oversize-at-step, "3"]
solid:
  executable: mock_solid
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 30, max_message_bytes: 1000000}
output: {progress: off}
checkpoint: {interval: 0.002}
