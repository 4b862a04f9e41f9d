# A misspelt key in the section of a partner that is not a built-in one (the C++ mock fluid):
# cosim checks only the partner keys, starts it, and the partner refuses its section at Init,
# naming file, line and key.
dimension: 2
gravity: [0, -9.81]
time: {end: 0.1, dt: 0.001}
fluid:
  executable: mock_fluid
  densty: 998
