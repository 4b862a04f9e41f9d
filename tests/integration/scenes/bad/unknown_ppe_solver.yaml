# refused: exit 2, line 10, key fluid.ppe.solver (unknown ppe solver)
dimension: 2
gravity: [0, -9.81]
time: {end: 0.05, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.2, 0.2]}
fluid:
  executable: isph
  particle_spacing: 0.01
  ppe: {solver: gauss}
  density: 1000
  regions:
    - {min: [0, 0], max: [0.05, 0.1]}
solid:
  executable: dem
  particles:
    - {id: 1, position: [0.1, 0.05], diameter: 0.003, density: 2500}
    - {id: 2, position: [0.15, 0.05], diameter: 0.003, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
coupling: {scheme: serial}
output: {progress: off}
checkpoint: {interval: 0.05}
