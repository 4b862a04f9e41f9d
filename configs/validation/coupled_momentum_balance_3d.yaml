# Momentum balance of fluid plus beads in 3D (the 2D case is
# coupled_momentum_balance.yaml, whose comment says what is checked): 20 glass beads (d = 2.7
# mm, 2500 kg/m^3) sink through still water in a 30 mm square tank, dx = 3 mm, and land on the
# floor at about 0.15 s; conservative momentum exchange, the DEM with symplectic Euler.
dimension: 3
gravity: [0, 0, -9.81]
time: {end: 0.2, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0, 0], max: [0.03, 0.03, 0.045]}
fluid:
  executable: isph
  particle_spacing: 0.003
  regions:
    - {min: [0, 0, 0], max: [0.03, 0.03, 0.036]}
  interaction: {drag: blended, buoyancy: pressure_gradient, momentum: conservative}
solid:
  executable: dem
  fill:
    - {min: [0.009, 0.009, 0.015], max: [0.021, 0.021, 0.027], arrangement: random, count: 20,
       diameter: 2.7e-3, density: 2500, seed: 3}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
  integrator: symplectic_euler
output: {frame_interval: 0.01}
