# A long run, for signals sent to cosim (SIGINT, SIGKILL).
dimension: 2
gravity: [0, -9.81]
time: {end: 1000.0, dt: 0.001}
fluid:
  executable: mock_fluid
  arguments: []
solid:
  executable: mock_solid
  arguments: []
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 20}
output: {progress: off}
checkpoint: {interval: 0.002}
