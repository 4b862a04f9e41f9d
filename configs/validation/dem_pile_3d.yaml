# Angle of repose of glass beads (d = 2.7 mm +-10 %, 2.5 g/cm^3, e = 0.5, mu = 0.2, rolling
# friction 0.05), 3D, by the fixed-funnel method as configs/validation/dem_pile.yaml: 5000
# beads drain from a square funnel (30 d wide, outlet 12 d square: at 8 d it jams) onto a square
# pedestal 30 d wide and 25 mm high whose top is a layer of fixed beads (on the bare pedestal
# the beads roll off). The flanks are measured along x and y through the centre (the heap on a
# square base is not a cone: its faces meet the edges' midpoints at the angle of repose).
# The outlet is 27 mm (10 d) above the base and ends 4 d above the heap's apex, as the
# fixed-funnel method keeps the funnel close to the heap: from 25 d above the base the beads
# would hit the heap at about 1.1 m/s and keep its flanks at 20.5 degrees whatever the
# friction (mu = 0.2 and 0.4 both 20.5); from 10 d, 23.0 and 25.8 (docs/validation.md).
# build/bin/dem_pile configs/validation/dem_pile_3d.yaml (3-4 minutes on 2 cores; run by
# bench/dem_pile/run.sh); docs/validation.md has the result.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 5.0, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.40, 0.40, 0.36]}
  boxes:  # the pedestal first, then the four outlet plates and the funnel's four walls
    - {min: [0.1595, 0.1595, 0.0], max: [0.2405, 0.2405, 0.025]}
    - {min: [0.1595, 0.1595, 0.055], max: [0.1838, 0.2405, 0.060]}
    - {min: [0.2162, 0.1595, 0.055], max: [0.2405, 0.2405, 0.060]}
    - {min: [0.1838, 0.1595, 0.055], max: [0.2162, 0.1838, 0.060]}
    - {min: [0.1838, 0.2162, 0.055], max: [0.2162, 0.2405, 0.060]}
    - {min: [0.1545, 0.1545, 0.055], max: [0.1595, 0.2455, 0.35]}
    - {min: [0.2405, 0.1545, 0.055], max: [0.2455, 0.2455, 0.35]}
    - {min: [0.1595, 0.1545, 0.055], max: [0.2405, 0.1595, 0.35]}
    - {min: [0.1595, 0.2405, 0.055], max: [0.2405, 0.2455, 0.35]}
solid:
  executable: dem
  fill:
    # the rough base: one layer of glued beads on the pedestal
    - {min: [0.1595, 0.1595, 0.025], max: [0.2405, 0.2405, 0.0280], arrangement: lattice,
       diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, fixed: true}
    - {min: [0.1595, 0.1595, 0.060], max: [0.2405, 0.2405, 0.34], arrangement: random,
       count: 5000, diameter: 2.43e-3, diameter_max: 2.97e-3, density: 2500, seed: 7}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2, rolling_friction: 0.05}
output: {frame_interval: 0.1}
