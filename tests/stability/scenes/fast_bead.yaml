# Hard case: a single bead shot down through clear water at 2 m/s (about 10 times its terminal
# speed): porosity near 1 around it, the drag law at eps -> 1 and a large relative velocity.
# The bead must slow down towards its terminal speed without the fluid blowing up.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.06, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.06, 0.12]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  particles:
    - {id: 1, position: [0.03, 0.10], velocity: [0, -2.0], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
