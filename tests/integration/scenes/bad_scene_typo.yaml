# A misspelt key: cosim must refuse the scene, name file, line and key, and start nothing.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
fluid:
  executable: mock_fluid
  densty: 998
