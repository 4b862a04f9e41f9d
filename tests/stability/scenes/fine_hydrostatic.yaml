# Hard case: still water at fine resolution, 80 particle rows deep (dx = 1.25 mm), dt = 2 ms.
# With the defaults (the symmetric pressure gradient of Eq. 14, no shifting) this still column
# reaches 3.6 m/s within 0.3 s, and one 160 rows deep blows up from the floor in 0.07 s: the sum
# form's error grows like p / dx (docs/accuracy-cost.md). The kernel-renormalized gradient with
# particle shifting keeps it still.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.00125
  pressure_gradient: corrected
  shifting: 0.5
  regions:
    - {min: [0, 0], max: [0.05, 0.1]}
