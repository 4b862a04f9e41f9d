# Seepage through a porous layer (2D): a layer of crushed rock (eps = 0.49, D50 = 15.9 mm: the
# porous dam of Liu et al. 1999) 0.1 m thick fills the width of a tank 0.3 m above its floor;
# water fills the layer and 0.2 m above it and drains through it into the empty space below.
# The model's own answer is a one-dimensional ODE for the column (Eq. 6 integrated over the
# water above and the layer, p = 0 at the surface and at the layer's lower face):
#   rho (H + C_r L) du/dt = -rho g (H + L) - eps rho L (a u + b u |u|),  dH/dt = u,
# u the Darcy velocity, a and b of Eqs. 9-10, H the water above the layer, L = 0.1 m.
# validation.fluid.PorousSeepage: the surface's fall over 0.3 s within 10 % of that ODE, and
# the volume (the mean interior density error) within 0.5 % at every step. In the layer the
# water's particles are twice as far apart as in the clear water (m / (eps rho)), which the
# default adaptive smoothing length follows (docs/fluid.md).
dimension: 2
gravity: [0, -9.81]
time: {end: 0.3, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.1, 0.7]}
fluid:
  executable: isph
  particle_spacing: 0.005
  regions:
    - {min: [0, 0.3], max: [0.1, 0.6]}
  porous_zones:
    - {min: [0, 0.3], max: [0.1, 0.4], porosity: 0.49, d50: 0.0159}
output: {frame_interval: 0.01}
