# The paper's validation case: dam break of water and glass beads (Sun, Sakai & Yamada 2013),
# 2D, at a default size that runs in about a minute on 2 cores (the README's main job).
# Paper's values: beads d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2; gate pulled up at 0.68 m/s;
# dt = 1e-4 s; water spacing "3 cm" in the paper, read as 3 mm (at bench scale 3 cm would put
# two particles across the column).
# ASSUMED (the paper's Fig. 2 with the tank and column sizes is not available to us; this
# comparison is qualitative, docs/validation.md): tank 0.30 m x 0.20 m; column 0.06 m wide
# behind a 9 mm gate at x = 0.06 m; 400 beads poured at random into the lower 0.08 m of the
# column (they settle in the water to about 0.05 m before the gate opens at t = 0.1 s); water
# to 0.09 m; contact stiffness 1000 N/m, so the DEM subcycles the 1e-4 s coupling step (about
# 6 substeps; a spring soft enough for 1e-4 s itself, k of order 10-100 N/m, would let the beads
# overlap by several per cent of d under the column's weight); each 2D bead stands for a
# sphere in a slab one diameter deep (docs/coupling.md).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.6, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.30, 0.20]}
  gate: {min: [0.060, 0.0], max: [0.069, 0.15], velocity: [0, 0.68], start_time: 0.1}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.06, 0.09]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.06, 0.08], arrangement: random, count: 400, diameter: 2.7e-3,
       density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
coupling: {scheme: serial}
output: {frame_interval: 0.02}
checkpoint: {interval: 0.1}
# What the paper's figures show, sampled into probes.csv (docs/probes.md): the fronts of the
# water and of the beads, and the load of the water and the beads on the gate at every step.
probes:
  - {name: water_front, kind: front, of: fluid, direction: [1, 0], interval: 0.005}
  - {name: bead_front, kind: front, of: beads, direction: [1, 0], interval: 0.005}
  - {name: gate_load, kind: force, wall: gate}
