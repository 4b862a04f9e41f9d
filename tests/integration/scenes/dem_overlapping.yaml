# Two beads that overlap by half a diameter at the start: the DEM must refuse, naming them.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 1.0e-4}
solid:
  executable: dem
  particles:
    - {id: 11, position: [0.0, 0.0], diameter: 2.7e-3, density: 2500}
    - {id: 12, position: [1.35e-3, 0.0], diameter: 2.7e-3, density: 2500}
    - {id: 13, position: [0.01, 0.0], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5}
output: {progress: off}
