# The fluid reports a stable step of -1 s.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 0.001}
fluid:
  executable: mock_fluid
  arguments: [--max-dt, "-1"]
solid:
  executable: mock_solid
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 10}
output: {progress: off}
