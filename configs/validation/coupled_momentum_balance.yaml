# Momentum balance of fluid plus beads: a cloud of 40 glass beads (d = 2.7 mm, 2500
# kg/m^3) sinking through still water in a 2D tank, with the conservative momentum exchange.
# validation.coupled.MomentumBalance* checks at every coupling step that the fluid's and the
# beads' momentum change by gravity and the walls alone, to round-off; the cloud starts in the
# middle of the water and lands on the floor at about 0.2 s. The DEM integrates with symplectic
# Euler, whose substeps each take the force they report, so that the impulse of the floor over a
# coupling step is dt times the DEM's mean wall force (velocity Verlet's half kicks straddle the
# coupling steps). The same scene with `momentum: eq6` (Akbari's Eq. 6) measures how far the
# paper's form is from conserving it.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.06, 0.08]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0], max: [0.06, 0.06]}
  interaction: {drag: blended, buoyancy: pressure_gradient, momentum: conservative}
solid:
  executable: dem
  fill:
    - {min: [0.018, 0.028], max: [0.042, 0.048], arrangement: random, count: 40,
       diameter: 2.7e-3, density: 2500, seed: 3}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
  integrator: symplectic_euler
output: {frame_interval: 0.01}
