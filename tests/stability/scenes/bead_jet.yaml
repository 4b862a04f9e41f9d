# Hard case: a jet of 40 beads thrown into still water at 1.5 m/s, 45 degrees down: a large
# relative velocity at the beads and porosity jumping from 1 to dense where they arrive.
# Since session 12 it names, as the bead cloud does, travelled shifting (A = 2), a relaxation time
# of 5 ms and the conservative momentum exchange: at this dt = 1e-4 s the default relaxation
# (alpha = 0.2 per step, a relaxation time of 0.5 ms) and per-step shifting put energy into the
# water (docs/validation.md).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.15, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.15, 0.12]}
fluid:
  executable: isph
  particle_spacing: 0.003
  shifting: 2.0
  shifting_distance: travelled
  relaxation_time: 0.005
  regions:
    - {min: [0, 0], max: [0.15, 0.045]}
  interaction: {drag: blended, buoyancy: pressure_gradient, momentum: conservative}
solid:
  executable: dem
  fill:
    - {min: [0.005, 0.07], max: [0.035, 0.1], arrangement: random, count: 40, diameter: 2.7e-3,
       density: 2500, seed: 3, velocity: [1.06, -1.06]}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
