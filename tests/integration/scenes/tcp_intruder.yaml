# Two C++ mocks over tcp on loopback, long enough for another local process to connect to both
# coupling sockets and try to take part (cases.py: fault_tcp_intruder_is_ignored).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 0.001}
fluid:
  executable: mock_fluid
  density: 1000
  kinematic_viscosity: 1.0e-3
solid:
  executable: mock_solid
  particles:
    - {id: 7, position: [0.10, 0.50], diameter: 0.010, density: 2500}
    - {id: 3, position: [0.20, 0.40], velocity: [0.05, 0.1], diameter: 0.004, density: 7800}
coupling: {scheme: serial, timeout: 20, transport: tcp}
output: {frame_interval: 0.25, progress: log}
checkpoint: {interval: 0.25, keep: 1}
