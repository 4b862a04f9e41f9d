# The glass-bead dam break of configs/glass_bead_dam_break.yaml in 3D at full size (not run in
# CI: 15k fluid particles after thinning, 12k beads, 60k boundary particles; Init relaxes the
# fluid around the beads for about a minute, then 0.5 s per step: about an hour on 2 cores).
# Paper's values: beads d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2; gate pulled up at 0.68 m/s;
# dt = 1e-4 s; water spacing 3 mm (the paper's "3 cm").
# ASSUMED (the paper's Fig. 2 is not available; qualitative comparison, docs/validation.md):
# tank 0.30 m long, 0.099 m wide (33 spacings), 0.20 m high; column 0.06 m long across the full width behind
# a 9 mm gate at x = 0.06 m; water to 0.09 m; 12000 beads poured at random into the lower 0.08
# m (they settle before the gate opens at t = 0.1 s); contact stiffness 1000 N/m (the DEM
# subcycles the coupling step).
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.6, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.30, 0.099, 0.20]}
  gate: {min: [0.060, 0.0, 0.0], max: [0.069, 0.099, 0.15], velocity: [0, 0, 0.68],
         start_time: 0.1}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0, 0], max: [0.06, 0.099, 0.09]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0, 0, 0], max: [0.06, 0.099, 0.08], arrangement: random, count: 12000,
       diameter: 2.7e-3, density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
coupling: {scheme: serial, timeout: 3600}  # Init relaxes the fluid around 12k beads: minutes
output: {frame_interval: 0.02}
checkpoint: {interval: 0.05}
# The fronts of the water and of the beads, and the load on the gate (docs/probes.md).
probes:
  - {name: water_front, kind: front, of: fluid, direction: [1, 0, 0], interval: 0.02}
  - {name: bead_front, kind: front, of: beads, direction: [1, 0, 0], interval: 0.02}
  - {name: gate_load, kind: force, wall: gate, interval: 0.001}
