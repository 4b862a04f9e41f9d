# Normal impact of a 2.7 mm glass bead on a wall at 0.5 m/s, no gravity.
# validation.dem.Restitution.WallImpact/*: restitution and contact duration within 1 % of the
# analytic linear spring-dashpot values, for e = 0.1, 0.5, 0.9 (the test sets e).
dimension: 3
gravity: [0, 0, 0]
time: {end: 0.002, dt: 1.0e-5}
geometry:
  planes: [{point: [0, 0, 0], normal: [1, 0, 0]}]
solid:
  executable: dem
  particles:
    - {id: 1, position: [1.377e-3, 0, 0], velocity: [-0.5, 0, 0], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5}
  steps_per_contact: 100
output: {frame_interval: 1.0e-4}
