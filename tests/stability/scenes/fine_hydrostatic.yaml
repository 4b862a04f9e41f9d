# Hard case: still water at fine resolution, 80 particle rows deep (dx = 1.25 mm), dt = 2 ms.
# With the defaults (the symmetric pressure gradient of Eq. 14, no shifting) this still column
# reaches 3.6 m/s within 0.3 s, and one 160 rows deep blows up from the floor in 0.07 s: the sum
# form's error grows like p / dx (docs/accuracy-cost.md). The kernel-renormalized gradient with
# particle shifting kept it within 0.08 m/s; with the wall pressure from the Neumann condition and
# the half-layer surface pressure as well (no shifting) the peak over the run is 0.9 mm/s, and
# 0.1 mm/s at 160 rows.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.00125
  pressure_gradient: corrected
  wall_pressure: extrapolated
  surface_pressure: half_layer
  regions:
    - {min: [0, 0], max: [0.05, 0.1]}
