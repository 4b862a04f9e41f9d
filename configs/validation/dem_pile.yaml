# Angle of repose of glass beads (d = 2.7 mm, 2.5 g/cm^3, e = 0.5, mu = 0.2: the paper's beads),
# 2D, by the fixed-funnel method: 700 beads drain from a funnel (a vertical hopper, 24 d wide,
# outlet 8 d) onto a pedestal 50 d wide and 25 mm high; the heap grows until it spills over
# both edges, and its flanks come to rest at the angle of repose (the pedestal fixes the heap's
# base, so beads rolling away on the floor do not flatten it). Diameters are spread by +-10 %
# (2.43-2.97 mm) so that the discs do not crystallize into a hexagonal packing, which 2D
# monodisperse discs do. rolling_friction 0.05 stands for the beads' small shape imperfections:
# without it discs keep rolling off the heap (about 5 degrees, still moving after 4 s).
# validation.dem.Pile.FixedFunnelHeap (tests/validation/dem/pile_test.cpp) runs two seeds and a
# frictional variant; docs/validation.md has the numbers. The run stops when the beads are at
# rest (at most time.end).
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
    - {min: [0.1675, 0.100], max: [0.2325, 0.30], arrangement: random, count: 700,
       diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.1}
