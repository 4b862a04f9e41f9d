# Elastic (e = 1), frictionless gas of 1000 glass beads in a closed box without gravity.
# validation.dem.EnergyConservation.ElasticGas3D: total energy drift below 0.1 % over 2e4
# steps at the default 20 steps per contact. `dem_settling --elastic` (bench/dem_settling/run.sh)
# runs 10k beads over 1e5 steps.
dimension: 3
gravity: [0, 0, 0]
time: {end: 0.2, dt: 1.0e-5}
geometry:
  tank: {min: [0, 0, 0], max: [0.0405, 0.0405, 0.0405]}
solid:
  executable: dem
  rotation: false
  fill:
    - {min: [0, 0, 0], max: [0.0405, 0.0405, 0.0405], spacing: 1.5, diameter: 2.7e-3,
       density: 2500, velocity_jitter: 0.5, seed: 11}
  contact: {stiffness: 1000, restitution: 1.0}
output: {frame_interval: 0.01}
