# Hard case: a dense bed of beads resting on the floor under still water: nothing may drift or
# creep. The test first lets the DEM alone settle the poured beads (0.3 s), then couples them
# with the water for 1.2 s: the first 0.2 s let the water take its share of the bed's load, the
# drift is measured over the last second.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.2, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.033, 0.08]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.033, 0.05]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.033, 0.03], arrangement: random, count: 60, diameter: 2.7e-3,
       density: 2500, seed: 2}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
