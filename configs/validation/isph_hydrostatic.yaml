# Still water column 0.2 m deep in a 0.1 m wide tank, 2D, dx = 5 mm (800 fluid particles).
# validation.fluid.Hydrostatic: after 2 s the interior pressure is within 1 % of rho g h (RMS
# over interior particles, relative to rho g H), the peak spurious velocity stays below
# 1e-3 sqrt(g H) and the free surface stays level, on the solver's defaults: the corrected
# pressure gradient, the walls' pressure from the Neumann condition and the half-layer surface
# pressure are what hold a hydrostatic field (docs/fluid.md; with Asai's Eq. 14, wall particles
# in the PPE and p = 0 at the surface the square lattice buckles and the water keeps moving at
# about 20 mm/s RMS).
dimension: 2
gravity: [0, -9.81]
time: {end: 2.0, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.3]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.2]}
output: {frame_interval: 0.1}
