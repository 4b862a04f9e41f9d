# One glass bead (d = 2.7 mm, 2500 kg/m^3) settling in still liquid, 3D, fluid spacing dx = d.
# nu = 6e-6 m^2/s gives a particle Reynolds number of about 100 at the terminal speed
# (0.222 m/s with Schiller-Naumann); validation.coupled.SettlingSphere* edit nu to 3e-5 (Re
# about 10) and change the drag law. The tank (11 d wide) slows the bead by its return flow;
# the bead starts 0.065 m up and is timed over 0.15-0.25 s. The water is 0.08 m deep under a
# 5 mm air gap at every spacing the tests use (a tank filled to its lid blows up at dx = 3.3 mm,
# docs/validation.md). The coupling kernel is twice as wide as the fluid's (coupling_width: 2): with the fluid's own kernel the bead's reaction drags
# the fluid it reads along and it settles 8 % too fast at Re 10 (docs/coupling.md).
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.25, dt: 2.0e-3}
geometry:
  tank: {min: [0, 0, 0], max: [0.03, 0.03, 0.085]}
fluid:
  executable: isph
  kinematic_viscosity: 6.0e-6
  particle_spacing: 0.0027
  regions:
    - {min: [0, 0, 0], max: [0.03, 0.03, 0.08]}
  interaction: {drag: ergun_wen_yu, buoyancy: archimedes, coupling_width: 2}
solid:
  executable: dem
  particles:
    - {id: 1, position: [0.015, 0.015, 0.065], diameter: 2.7e-3, density: 2500}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
output: {frame_interval: 0.01}
