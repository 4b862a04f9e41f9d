# Angle of repose of glass beads (d = 2.7 mm +-10 %, 2.5 g/cm^3, e = 0.5, mu = 0.2, rolling
# friction 0.05), 3D, by the fixed-funnel method as configs/validation/dem_pile.yaml: 5000
# beads drain from a square funnel (30 d wide, outlet 8 d square) onto a square pedestal 30 d
# wide and 25 mm high. The flanks are measured along x and y through the centre (the heap on a
# square base is not a cone: its faces meet the edges' midpoints at the angle of repose).
# Run by bench/dem_pile/run.sh (about 5 minutes on 2 cores). No heap forms here (docs/validation.md):
# the beads roll off the flat pedestal; a 3D measurement needs a rough base (fixed beads).
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 5.0, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.40, 0.40, 0.36]}
  boxes:  # the pedestal first, then the four outlet plates and the funnel's four walls
    - {min: [0.1595, 0.1595, 0.0], max: [0.2405, 0.2405, 0.025]}
    - {min: [0.1595, 0.1595, 0.095], max: [0.1892, 0.2405, 0.100]}
    - {min: [0.2108, 0.1595, 0.095], max: [0.2405, 0.2405, 0.100]}
    - {min: [0.1892, 0.1595, 0.095], max: [0.2108, 0.1892, 0.100]}
    - {min: [0.1892, 0.2108, 0.095], max: [0.2108, 0.2405, 0.100]}
    - {min: [0.1545, 0.1545, 0.095], max: [0.1595, 0.2455, 0.35]}
    - {min: [0.2405, 0.1545, 0.095], max: [0.2455, 0.2455, 0.35]}
    - {min: [0.1595, 0.1545, 0.095], max: [0.2405, 0.1595, 0.35]}
    - {min: [0.1595, 0.2405, 0.095], max: [0.2405, 0.2455, 0.35]}
solid:
  executable: dem
  fill:
    - {min: [0.1595, 0.1595, 0.100], max: [0.2405, 0.2405, 0.34], arrangement: random,
       count: 5000, diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.1}
