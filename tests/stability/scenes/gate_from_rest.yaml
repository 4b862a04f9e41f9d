# Hard case: the water column of the glass-bead dam break without beads, behind a gate that
# starts at 0.68 m/s from rest at t = 0 (an impulsive start: the wall velocity jumps).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.30, 0.20]}
  gate: {min: [0.060, 0.0], max: [0.069, 0.15], velocity: [0, 0.68], start_time: 0.0}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.06, 0.09]}
