# The solid reports a stable step of 1e-12 s: a coupling step of 1 ms would need 10^9
# subcycles, beyond the protocol's 1,000,000.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 0.001}
fluid:
  executable: mock_fluid
solid:
  executable: mock_solid
  arguments: [--max-dt, "1e-12"]
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 10}
output: {progress: off}
