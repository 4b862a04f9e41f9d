# 2D version of dem_incline_rolling.yaml (a sphere moving in the plane): 20 degrees, mu = 0.2,
# rolls with a = 5/7 g sin(theta). validation.dem.Incline.Rolling2D: within 1 %.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 1.0e-4}
geometry:
  planes: [{point: [0, 0], normal: [0.3420201433256687, 0.9396926207859084]}]
solid:
  executable: dem
  particles:
    - {id: 1, position: [4.6172719e-4, 1.2685851e-3], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {frame_interval: 0.01}
