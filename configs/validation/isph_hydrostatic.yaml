# Still water column 0.2 m deep in a 0.1 m wide tank, 2D, dx = 5 mm (800 fluid particles).
# validation.fluid.Hydrostatic: after 2 s the interior pressure is within 1 % of rho g h (RMS
# over interior particles, relative to rho g H), the peak spurious velocity stays below
# 1e-3 sqrt(g H) and the free surface stays level. Still water needs boundary conditions that
# are consistent with a hydrostatic field: the pressure gradient exact for linear fields, the
# walls' pressure from a Neumann condition, and the surface particles at the pressure of the
# half spacing of water above them (docs/fluid.md); they hold it from the initial lattice, not
# from a disordered start (docs/validation.md). With the defaults (symmetric Eq. 14, wall
# particles in the PPE, p = 0 at the surface) the column falls, its square lattice buckles and
# the water keeps moving at about 20 mm/s RMS (docs/validation.md). This case also set the
# default relaxation alpha with those defaults (the paper does the same).
dimension: 2
gravity: [0, -9.81]
time: {end: 2.0, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.3]}
fluid:
  pressure_gradient: corrected
  wall_pressure: extrapolated
  surface_pressure: half_layer
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.2]}
output: {frame_interval: 0.1}
