# Hard case: a cloud of beads falls into still water. Porosity jumps from 1 to dense at the
# cloud's edge (the paper's own weak point) and the beads hit the surface at about 1 m/s.
# What it takes at this dt = 1e-4 s (session 12, measured over seeds 1-7; docs/validation.md):
# shifting by the distance travelled (per-step shifting, 0.5 h^2 grad C every 1e-4 s, stirred the
# still water: its energy rose by 0.14 J/m before the cloud arrived), a relaxation time of 5 ms
# instead of alpha = 0.2 per step (a relaxation time of 0.5 ms here; 2-3 ms gave spikes of 12-29
# kPa) and the conservative momentum exchange (Eq. 6's form: spikes up to 23 kPa).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.4, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.099, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.003
  shifting: 2.0
  shifting_distance: travelled
  relaxation_time: 0.005
  regions:
    - {min: [0, 0], max: [0.099, 0.045]}
  interaction: {drag: blended, buoyancy: pressure_gradient, momentum: conservative}
solid:
  executable: dem
  fill:
    - {min: [0.03, 0.09], max: [0.07, 0.13], arrangement: random, count: 120, diameter: 2.7e-3,
       density: 2500, seed: 5}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
