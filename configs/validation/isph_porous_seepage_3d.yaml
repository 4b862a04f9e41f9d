# The seepage case of isph_porous_seepage.yaml in 3D: the same rock layer (eps = 0.49, D50 =
# 15.9 mm, 0.1 m thick, 0.3 m above the floor) across a square tank 0.05 m wide, water 0.2 m
# above it draining into the empty space below; the same one-dimensional ODE is the model's
# answer. validation.fluid.PorousSeepage.ThreeDimensional: the surface's fall over 0.3 s
# within 10 % of the ODE, the volume within 0.5 % at every step (10 x 10 columns of 5 mm,
# 6,000 fluid particles; the 3D path of the porous zones, their ramped faces and the
# adaptive smoothing length).
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.3, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0, 0], max: [0.05, 0.05, 0.7]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0, 0.3], max: [0.05, 0.05, 0.6]}
  porous_zones:
    - {min: [0, 0, 0.3], max: [0.05, 0.05, 0.4], porosity: 0.49, d50: 0.0159}
output: {frame_interval: 0.01}
