# restart.kinematic_bed_bitwise: a bed of fixed (kinematic) beads moved down at 10 mm/s through
# a viscous liquid, fluid and DEM through cosim (configs/validation/coupled_packed_bed.yaml,
# shortened): the restart repeats the run bitwise and the beads move exactly at their velocity.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.02, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.0324, 0.08]}
fluid:
  executable: isph
  kinematic_viscosity: 1.0e-4
  particle_spacing: 0.0027
  adaptive_smoothing: true
  pressure_gradient: corrected
  wall_pressure: extrapolated
  regions:
    - {min: [0, 0], max: [0.0324, 0.0675]}
  interaction: {drag: ergun_wen_yu, buoyancy: none, initial_relaxation_tolerance: 0.01}
solid:
  executable: dem
  fill:
    - {min: [0, 0.0243], max: [0.0324, 0.0432], arrangement: lattice, diameter: 2.7e-3,
       density: 2500, fixed: true, velocity: [0, -0.01]}
output: {frame_interval: 0.005}
checkpoint: {interval: 0.005}
