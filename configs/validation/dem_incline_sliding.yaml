# A glass bead on a 30 degree incline with mu = 0.1: tan(30 deg) > 3.5 mu, so it slides with
# a = g (sin(theta) - mu cos(theta)). validation.dem.Incline.Sliding3D: within 1 %.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.3, dt: 1.0e-4}
geometry:
  planes: [{point: [0, 0, 0], normal: [0.5, 0, 0.8660254037844386]}]
solid:
  executable: dem
  particles:
    - {id: 1, position: [6.75e-4, 0, 1.1691343e-3], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.1}
output: {frame_interval: 0.01}
