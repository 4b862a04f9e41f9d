# Dam break through a porous dam of crushed rock: Liu, Lin, Chang & Sakakiyama (1999),
# J. Waterway Port Coastal Ocean Eng. 125(6):322-330. 2D section, geometry and rock from the
# paper (tests/validation/data/liu_1999_porous_dam_break.csv): tank 0.89 m x 0.58 m, reservoir
# 0.29 m wide filled to 0.35 m, a 0.025 m water layer over the whole bottom, porous dam
# 0.30 <= x <= 0.59 m, D50 = 15.9 mm, porosity 0.49. The gate is removed at t = 0 (not
# modelled). CI resolution dx = 10 mm; bench/fluid_validation runs dx = 5 mm.
# validation.fluid.PorousDamBreak: free-surface profiles at t = 0.35 ... 1.95 s (target 0.02 m)
# and the volume (0.5 %).
# The resistance takes the volume-averaged form (Eq. 6 as printed resists eps = 0.49 times less
# with the same constants; docs/fluid.md) with the constants of Jensen, Jacobsen & Christensen
# (2014), Coastal Eng. 84:56-72, with which the published VOF reproduction of this case runs
# (OpenFOAM's porousDamBreak): alpha = 500, beta = 2 (1 + 7.5 / KC) with KC = 128. With Akbari's
# alpha_c = 200, beta_c = 1.1 (the solver's defaults) the dam passes its water 16-23 % too easily
# and the late profiles are further off (validation.fluid.PorousDamBreak.Akbari*, bound 0.03 m).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.95, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.89, 0.58]}
fluid:
  executable: isph
  particle_spacing: 0.01
  resistance: {form: volume_averaged, alpha_c: 500, beta_c: 2.117}
  regions:
    - {min: [0, 0], max: [0.29, 0.35]}
    - {min: [0.29, 0], max: [0.89, 0.025]}
  porous_zones:
    - {min: [0.30, 0], max: [0.59, 0.58], porosity: 0.49, d50: 0.0159}
output: {frame_interval: 0.05}
