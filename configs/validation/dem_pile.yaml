# Angle of repose of glass beads (d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2, the paper's beads),
# 2D: a loose column of 450 beads against the tank's back wall drains slowly past a gate
# lifted at 5 cm/s (a quasi-static pour), and the deposit's free surface comes to rest at the
# angle of repose. validation.dem.Pile.FormsAHeapAndReportsItsAngle: a heap forms (flank
# steeper than 10 degrees, at rest) and its angle is reported against the 22-25 degrees
# measured for dry glass beads (Zhou et al. 2002, Lube et al. 2004): we get about 14 degrees
# (docs/validation.md: not in that range; mu = 0.2, the paper's, lets the discs slide, and the
# rolling friction changes little between 0.05 and 0.15). The packing fraction of the
# deposit's core is reported. rolling_friction 0.05 stands for the beads' small shape
# imperfections: without it a pour spreads into a monolayer.
dimension: 2
gravity: [0, -9.81]
time: {end: 3.0, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.30, 0.20]}
  gate: {min: [0.060, 0.0], max: [0.062, 0.15], velocity: [0, 0.05], start_time: 0.05}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.06, 0.10], arrangement: random, count: 450, diameter: 2.7e-3,
       density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.5}
