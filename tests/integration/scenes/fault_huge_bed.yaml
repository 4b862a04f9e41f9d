# A lattice of micrometre beads in a 0.3 m box: about 10^16 beads.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.01, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.3, 0.3, 0.3]}
solid:
  executable: dem
  fill:
    - {min: [0, 0, 0], max: [0.3, 0.3, 0.2], diameter: 1.0e-6, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {progress: off}
