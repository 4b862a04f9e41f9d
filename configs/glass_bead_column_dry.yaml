# Dry collapse of a column of glass beads when the gate is pulled up: the solid half of the
# paper's glass-bead dam break (Sun, Sakai & Yamada 2013), run by the DEM alone.
# Bead properties are the paper's (d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2; gate pulled up
# at 0.68 m/s). ASSUMED (the paper's Fig. 2 is not available): tank 0.30 m x 0.20 m, a loose
# random column of 450 beads 0.06 m wide (it settles to about 0.06 m high before the gate
# opens at 0.05 s) behind a 2 mm gate at x = 0.06 m, contact stiffness 1000 N/m (the DEM
# subcycles the 1e-4 s coupling step). A lattice column crystallizes and barely moves.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.6, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.30, 0.20]}
  gate: {min: [0.060, 0.0], max: [0.062, 0.15], velocity: [0, 0.68], start_time: 0.05}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.06, 0.10], arrangement: random, count: 450, diameter: 2.7e-3,
       density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {frame_interval: 0.02}
checkpoint: {interval: 0.2}
