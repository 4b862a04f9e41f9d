# The two C++ mocks of mock_pair_serial.yaml with a pressure probe, which the mock fluid does not
# measure (it announces no "probes" capability).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.2, dt: 0.001}
fluid:
  executable: mock_fluid
  density: 1000
  kinematic_viscosity: 1.0e-3
solid:
  executable: mock_solid
  particles:
    - {id: 7, position: [0.10, 0.50], diameter: 0.010, density: 2500}
    - {id: 3, position: [0.20, 0.40], velocity: [0.05, 0.1], diameter: 0.004, density: 7800}
coupling: {scheme: serial, timeout: 20}
output: {frame_interval: 0.05, progress: log}
checkpoint: {interval: 0.05, keep: 3}
probes:
  - {name: sensor, kind: pressure, position: [0.1, 0.1]}
