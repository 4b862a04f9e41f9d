# Water 0.1 m deep held by a gate 0.1 m from the back wall, 2D, dx = 5 mm (400 fluid
# particles); the gate is pulled up at 0.68 m/s from t = 0.5 s and the column collapses.
# validation.fluid.GateForce: while it holds, the fluid's force on the gate (fluid.wall_force
# of the moving walls in metrics.csv) averages rho g H^2 / 2 = 49.05 N/m within 5 %; over the
# whole run, at every step, the fluid's momentum changes by gravity and the walls' force alone
# (to round-off: each pair of Eq. 14 and of the viscous term gives its two particles equal and
# opposite momentum in clear water); and the volume within 0.5 % at every step (the still
# water reads up to 0.61 % at a step of 2 ms, 0.39 % at this scene's 1 ms).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.7, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.4, 0.2]}
  gate: {min: [0.1, 0.0], max: [0.115, 0.15], velocity: [0, 0.68], start_time: 0.5}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0], max: [0.1, 0.1]}
output: {frame_interval: 0.05}
