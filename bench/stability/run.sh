#!/usr/bin/env bash
# Long versions of the hard cases of tests/stability/ (the tests run them short to fit CI):
#   beads_resting_on_floor.yaml to 10 s (the test: 1 s): largest bead drift, fluid speed,
#   mean density error and |p| over the whole run.
# Writes its run folders under bench/results/stability/ and bench/results/stability.csv.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/stability"
mkdir -p "$out"
end=${END:-10.0}
/usr/bin/python3 - "$root" "$out" "$end" <<'PY'
import csv, os, subprocess, sys, time
import numpy as np, yaml
root, out, end = sys.argv[1], sys.argv[2], float(sys.argv[3])
sys.path.insert(0, os.path.join(root, "scripts"))
import run_frames
scene = yaml.safe_load(open(os.path.join(root, "tests/stability/scenes/beads_resting_on_floor.yaml")))
scene["time"]["end"] = end
scene["output"] = {"frame_interval": 1.0, "progress": "off"}
path = os.path.join(out, "beads_resting_on_floor_%gs.yaml" % end)
yaml.safe_dump(scene, open(path, "w"), sort_keys=False)
run = path[:-5]
start = time.monotonic()
subprocess.run([os.path.join(root, "build/bin/cosim"), path, "--output", run, "--overwrite"],
               check=True, stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
wall = time.monotonic() - start
solid = run_frames.frames(run, "solid")
x0, _, _ = run_frames.read_frame(solid[0][1])
d = scene["solid"]["fill"][0]["diameter"]
drift = []
for t, f in solid:
    x, _, _ = run_frames.read_frame(f)
    drift.append((t, float(np.max(np.linalg.norm(x - x0, axis=1))) / d))
m = np.genfromtxt(os.path.join(run, "metrics.csv"), delimiter=",", names=True)
row = dict(case="beads_resting_on_floor", end_s=end, wall_s=round(wall, 1),
           max_bead_drift_d=max(v for _, v in drift),
           max_fluid_speed=float(m["fluidmax_speed"].max()),
           mean_fluid_speed_last_s=float(m["fluidmax_speed"][m["time"] > end - 1].mean()),
           max_density_error=float(np.abs(m["fluiddensity_error_mean"]).max()))
print("beads resting on the floor, %g s (%.0f s wall): largest bead drift %.4f d (by frame: %s), "
      "peak fluid speed %.3f m/s (mean of the last second's peaks %.3f m/s), mean density "
      "error <= %.4f" % (end, wall, row["max_bead_drift_d"],
                         ", ".join("%.0f s %.3f" % r for r in drift), row["max_fluid_speed"],
                         row["mean_fluid_speed_last_s"], row["max_density_error"]))
with open(os.path.join(out, "..", "stability.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(row))
    w.writeheader()
    w.writerow(row)
PY
