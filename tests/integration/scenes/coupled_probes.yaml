# The small water-and-beads dam break (coupled_dam_break_small.yaml) with a probe of every kind,
# each on its own schedule, for the probes' restart case.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.03, dt: 1.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.10, 0.08]}
  gate: {min: [0.030, 0.0], max: [0.039, 0.07], velocity: [0, 0.68], start_time: 0.01}
fluid:
  executable: isph
  particle_spacing: 0.003
  shifting: 0.5
  regions:
    - {min: [0, 0], max: [0.03, 0.045]}
  interaction: {drag: blended, buoyancy: pressure_gradient}
solid:
  executable: dem
  fill:
    - {min: [0, 0], max: [0.03, 0.03], arrangement: random, count: 60, diameter: 2.7e-3,
       density: 2500, seed: 3}
  contact: {stiffness: 1000, restitution: 0.5, friction: 0.2}
coupling: {scheme: serial, timeout: 60}
output: {frame_interval: 0.01, progress: log}
checkpoint: {interval: 0.01, keep: 3}
probes:
  - {name: gauge, kind: water_level, position: [0.015, 0.0], interval: 1.0e-3}
  - {name: sensor, kind: pressure, position: [0.0, 0.005]}
  - {name: flow, kind: velocity, position: [0.02, 0.01], interval: 5.0e-4}
  - {name: load, kind: force, wall: gate}
  - {name: floor, kind: force, wall: tank.y_min, interval: 1.0e-3}
  - {name: water_front, kind: front, of: fluid, direction: [1, 0], interval: 2.0e-3}
  - {name: bead_front, kind: front, of: beads, direction: [1, 0], interval: 2.0e-3}
  - {name: bed, kind: bed_height, position: [0.015, 0.0], interval: 1.0e-3}
