# Flow through a packed bed against the Ergun equation, 2D. A square lattice of touching beads
# (d = 2.7 mm: slab porosity eps = 1 - pi/6 = 0.476) filling the tank's width is moved down
# at V = 10 mm/s through a viscous liquid (nu = 1e-4 m^2/s) in a tank with a free surface
# above, so the liquid it displaces passes up through it at the superficial relative velocity V
# (Re_p = 0.27).
# validation.coupled.PackedBed.PressureDropMatchesErgun: the pressure gradient inside the bed,
# less the hydrostatic part, within 5 % of Ergun's (drag: ergun_wen_yu). The bed is kinematic
# (`fixed` beads keep their `velocity`): the test moves it in-process, `cosim` through the DEM,
# and bench/accuracy_cost sweeps it.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.2, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.0324, 0.12]}
fluid:
  executable: isph
  kinematic_viscosity: 1.0e-4
  particle_spacing: 0.0027
  regions:
    - {min: [0, 0], max: [0.0324, 0.108]}
  interaction: {drag: ergun_wen_yu, buoyancy: none}
solid:
  executable: dem
  fill:
    - {min: [0, 0.045], max: [0.0324, 0.0774], arrangement: lattice, diameter: 2.7e-3,
       density: 2500, fixed: true, velocity: [0, -0.01]}
output: {frame_interval: 0.01}
