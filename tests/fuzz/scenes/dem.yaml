# The solid partner's fuzzing scene: a few beads.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.1]}
solid:
  executable: dem
  particles:
    - {id: 1, position: [0.02, 0.02], diameter: 0.005, density: 2500}
    - {id: 2, position: [0.04, 0.02], diameter: 0.005, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
