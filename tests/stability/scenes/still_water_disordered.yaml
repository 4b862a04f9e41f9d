# The still water of still_water.yaml from a disordered start: each lattice point moved by up
# to 0.1 dx along each axis (fluid.regions[].jitter). The particles rearrange, and after the
# first 0.1 s the peak speed stays below 0.05 sqrt(g H) (bench/robustness, at 20 to 80 rows).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.05, 0.1], jitter: 0.1}
output: {frame_interval: 0.1}
