# Angle of repose of glass beads (d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2: the paper's beads),
# 2D, by the fixed-funnel method: 700 beads drain from a funnel (a vertical hopper, 24 d wide,
# outlet 8 d) onto a pedestal 50 d wide and 25 mm high, roughened by a row of fixed beads as the
# bases of repose experiments are (glued beads: on the bare pedestal the heap's foot slides and
# the flanks come out at 9-13 degrees). The heap grows until it spills over both edges, and its
# flanks come to rest at the angle of repose. Diameters are spread by +-10 % (2.43-2.97 mm) so
# that the discs do not crystallize into a hexagonal packing, which monodisperse discs do.
# rolling_friction 0.05 stands for the beads' small shape imperfections: without it discs keep
# rolling off the heap. validation.dem.Pile.FixedFunnelHeapReportsItsAngle
# (tests/validation/dem/pile_test.cpp) runs two seeds; docs/validation.md has the numbers. The
# run stops when the beads are at rest (at most time.end).
dimension: 2
gravity: [0, -9.81]
time: {end: 4.0, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.40, 0.32]}
  boxes:  # the pedestal first, then the funnel's outlet plates and its walls
    - {min: [0.1325, 0.0], max: [0.2675, 0.025]}
    - {min: [0.1625, 0.095], max: [0.189, 0.100]}
    - {min: [0.211, 0.095], max: [0.2375, 0.100]}
    - {min: [0.1625, 0.100], max: [0.1675, 0.31]}
    - {min: [0.2325, 0.100], max: [0.2375, 0.31]}
solid:
  executable: dem
  fill:
    # the rough base: one row of glued beads on the pedestal
    - {min: [0.1325, 0.025], max: [0.2675, 0.0280], arrangement: lattice, diameter: 2.43e-3,
       diameter_max: 2.97e-3, density: 2500, fixed: true}
    - {min: [0.1675, 0.100], max: [0.2325, 0.30], arrangement: random, count: 700,
       diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.1}
