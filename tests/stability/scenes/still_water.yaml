# Still water 0.1 m deep in a tank 0.05 m wide, 2D, from the lattice: 20 particle rows at dx =
# 5 mm. bench/robustness runs it at 20, 40, 80 and 160 rows (stability.FluidHardCases at 160):
# the peak speed over 1 s stays below 0.01 sqrt(g H) at every resolution.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.05, 0.15]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.05, 0.1]}
output: {frame_interval: 0.1}
