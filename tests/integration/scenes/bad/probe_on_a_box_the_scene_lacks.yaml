# refused: exit 2, line 15, key probes[0].wall (a force probe on a box the scene does not have)
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
geometry:
  tank: {min: [0, 0], max: [0.3, 0.2]}
fluid:
  executable: isph
  particle_spacing: 0.01
  regions:
    - {min: [0, 0], max: [0.1, 0.1]}
probes:
  - name: breakwater
    kind: force
    wall: boxes.0
