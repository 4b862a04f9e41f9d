# The fluid hangs at step 3 with a long coupling.timeout: a stop signal must end the wait
# within PartnerLink::kSignalGrace, not after the timeout (cases.py:
# fault_signal_while_partner_hangs).
dimension: 2
gravity: [0, -9.81]
time: {end: 1.0, dt: 0.001}
fluid:
  executable: mock_fluid
  arguments: [--hang-at-step, "3"]
solid:
  executable: mock_solid
  particles:
    - {id: 1, position: [0, 1], diameter: 0.01, density: 2500}
coupling: {timeout: 60}
output: {progress: off}
checkpoint: {interval: 0.002}
