# 3D, the solid reporting a stable step of 0.3 ms so that cosim subcycles it 4 times per
# 1 ms coupling step.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.05, dt: 0.001}
fluid:
  executable: mock_fluid
  kinematic_viscosity: 1.0e-3
solid:
  executable: mock_solid
  arguments: [--max-dt, "0.0003"]
  particles:
    - {id: 0, position: [0.1, 0.1, 0.5], velocity: [0.01, -0.02, 0], diameter: 0.01, density: 2500}
output: {progress: off}
