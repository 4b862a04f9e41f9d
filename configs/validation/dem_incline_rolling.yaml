# A glass bead on a 10 degree incline with mu = 0.2: tan(10 deg) < 3.5 mu, so it rolls without
# slip with a = 5/7 g sin(theta). validation.dem.Incline.Rolling3D: within 1 %.
# Incline normal (sin 10, 0, cos 10); the bead starts touching it.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.3, dt: 1.0e-4}
geometry:
  planes: [{point: [0, 0, 0], normal: [0.17364817766693033, 0, 0.984807753012208]}]
solid:
  executable: dem
  particles:
    - {id: 1, position: [2.3442504e-4, 0, 1.3294905e-3], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {frame_interval: 0.01}
