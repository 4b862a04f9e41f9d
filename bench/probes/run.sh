#!/usr/bin/env bash
# What probes cost: the 51k dam break of bench/fluid_dam_break_50k (dx = a/160) for 0.02 s with
# one probe of every fluid kind (two water levels, a pressure, a velocity, a front and a force on
# the floor) sampled at every step. Prints the fluid's compute per step and the part of it spent
# on the probes (fluid.seconds_probes of metrics.csv). THREADS (default 2).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/probes"
mkdir -p "$out"
cat > "$out/dam_break_probes.yaml" <<YAML
dimension: 2
gravity: [0, -9.81]
time: {end: 0.02, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [0.6, 0.3]}
fluid:
  executable: isph
  particle_spacing: 0.000625
  regions: [{min: [0, 0], max: [0.1, 0.2]}]
output: {progress: off}
probes:
  - {name: gauge_1, kind: water_level, position: [0.05, 0.0]}
  - {name: gauge_2, kind: water_level, position: [0.3, 0.0]}
  - {name: sensor, kind: pressure, position: [0.0, 0.01]}
  - {name: flow, kind: velocity, position: [0.05, 0.1]}
  - {name: surge, kind: front, of: fluid, direction: [1, 0]}
  - {name: floor, kind: force, wall: tank.y_min}
YAML
OMP_NUM_THREADS=${THREADS:-2} "$root/build/bin/cosim" "$out/dam_break_probes.yaml" \
  --output "$out/dam_break_probes" --overwrite > /dev/null 2>&1
/usr/bin/python3 - "$out/dam_break_probes/metrics.csv" <<'PY'
import sys
import numpy as np
m = np.genfromtxt(sys.argv[1], delimiter=",", names=True)
step, probes = 1e3 * m["wall_fluid"].mean(), 1e3 * m["fluidseconds_probes"].mean()
print("%d steps: fluid compute %.1f ms per step, of which the six probes %.2f ms (%.1f %%)" %
      (len(m), step, probes, 100 * probes / step))
PY
