# Hard case: a cloud of beads falls into still water. Porosity jumps from 1 to dense at the
# cloud's edge (the paper's own weak point) and the beads hit the surface at about 1 m/s. The
# coupling step of 1e-4 s is a tenth of the flow's own: the solver's shifting and density
# relaxation act per step of the flow's time scale, not per step (docs/fluid.md).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.4, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.099, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.099, 0.045]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0.03, 0.09], max: [0.07, 0.13], arrangement: random, count: 120, diameter: 2.7e-3,
       density: 2500, seed: 5}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
