# Hard case: a hydrostatic tank with one row of beads resting on the floor (the CI version
# runs 1 s; bench/stability/run.sh runs 10 s). Nothing may drift or creep.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.0594, 0.08]}
fluid:
  executable: isph
  particle_spacing: 0.0033
  regions:
    - {min: [0, 0], max: [0.0594, 0.0495]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.0594, 0.0027], arrangement: lattice, diameter: 2.7e-3,
       density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
