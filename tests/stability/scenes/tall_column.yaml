# Hard case: a dam break of a column 0.3 m wide and 0.6 m tall at dx = 5 mm (7,200 particles,
# 120 rows), run on past the surge's impact on the far wall, its run-up and the wave that comes
# back (1.2 s). Nothing may blow up; the volume must hold.
dimension: 2
gravity: [0, -9.81]
time: {end: 1.2, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [1.6, 0.8]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.3, 0.6]}
output: {frame_interval: 0.1}
