# No solid section: cosim must start no solid process.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.01, dt: 0.001}
fluid: {executable: mock_fluid}
output: {progress: off}
