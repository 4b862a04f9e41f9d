# Hard case: a jet of 40 beads thrown into still water at 1.5 m/s, 45 degrees down: a large
# relative velocity at the beads and porosity jumping from 1 to dense where they arrive.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.15, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.15, 0.12]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.15, 0.045]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0.005, 0.07], max: [0.035, 0.1], arrangement: random, count: 40, diameter: 2.7e-3,
       density: 2500, seed: 3, velocity: [1.06, -1.06]}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
