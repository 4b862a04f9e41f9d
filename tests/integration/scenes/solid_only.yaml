# No fluid section: cosim must start no fluid process; the beads fall freely.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
solid:
  executable: mock_solid
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
output: {progress: off}
