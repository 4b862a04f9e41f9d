# 2D sliding case: 40 degrees, mu = 0.2 (tan 40 > 3.5 mu): a = g (sin - mu cos).
# validation.dem.Incline.Sliding2D: within 1 %.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 1.0e-4}
geometry:
  planes: [{point: [0, 0], normal: [0.6427876096865393, 0.766044443118978]}]
solid:
  executable: dem
  particles:
    - {id: 1, position: [8.6776327e-4, 1.0341600e-3], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {frame_interval: 0.01}
