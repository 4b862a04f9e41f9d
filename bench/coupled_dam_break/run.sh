#!/usr/bin/env bash
# Cost of the coupled glass-bead dam break (configs/glass_bead_dam_break.yaml) against size:
# the default scene (dx = 3 mm, 400 beads) and the same tank at dx = 1.5 mm with 1600 beads of
# half the diameter (N to 4N on both sides), STEPS coupling steps each (default 500), on 1 and
# 2 threads per partner. Prints wall seconds per coupling step, particle-steps per second
# (fluid + beads), the shares of fluid, solid and exchange, and writes
# bench/results/coupled_dam_break.csv.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/coupled_dam_break"
mkdir -p "$out"
steps=${STEPS:-500}
"$root/scripts/build" >/dev/null
csv="$root/bench/results/coupled_dam_break.csv"
echo "case,threads,fluid_particles,beads,steps,s_per_step,particle_steps_per_s,fluid_share,solid_share,exchange_share" > "$csv"
for size in 1 4; do
  /usr/bin/python3 - "$root" "$out" "$size" "$steps" <<'PY'
import sys, yaml
root, out, size, steps = sys.argv[1], sys.argv[2], int(sys.argv[3]), int(sys.argv[4])
scene = yaml.safe_load(open(root + "/configs/glass_bead_dam_break.yaml"))
scene["time"]["end"] = steps * scene["time"]["dt"]
scene["time"]["dt"] = scene["time"]["dt"]
scene["fluid"]["executable"] = root + "/build/bin/isph"
scene["solid"]["executable"] = root + "/build/bin/dem"
scene["geometry"]["gate"]["start_time"] = 0.0
if size == 4:
    scene["fluid"]["particle_spacing"] /= 2
    fill = scene["solid"]["fill"][0]
    fill["diameter"] /= 2
    fill["count"] *= 4
scene["output"] = {"progress": "off"}
scene["checkpoint"] = {"interval": 0}
yaml.safe_dump(scene, open("%s/size%d.yaml" % (out, size), "w"))
PY
  for threads in 1 2; do
    run="$out/size${size}_t$threads"
    OMP_NUM_THREADS=$threads "$root/build/bin/cosim" "$out/size$size.yaml" --output "$run" \
      --overwrite >/dev/null 2>&1 || { echo "size $size threads $threads failed: $run/cosim.log"; continue; }
    /usr/bin/python3 - "$run" "$size" "$threads" "$csv" <<'PY'
import re, sys
import numpy as np
run, size, threads, csv = sys.argv[1], sys.argv[2], sys.argv[3], sys.argv[4]
m = np.genfromtxt(run + "/metrics.csv", delimiter=",", names=True)[1:]  # the first step warms up
log = open(run + "/cosim.log").read()
fluid = int(re.search(r"fluid: (\d+) particles", log).group(1))
beads = int(re.search(r"solid: (\d+) particles", log).group(1))
wall = m["wall_step"].sum()
share = lambda k: m[k].sum() / wall
rate = (fluid + beads) * len(m) / wall
print("size x%s, %s thread(s): %d fluid + %d beads, %.2f ms per coupling step, %.3g particle-steps/s, "
      "fluid %.0f %%, solid %.0f %%, exchange %.0f %%" % (size, threads, fluid, beads,
      1e3 * wall / len(m), rate, 100 * share("wall_fluid"), 100 * share("wall_solid"),
      100 * share("wall_exchange")))
open(csv, "a").write("x%s,%s,%d,%d,%d,%.6f,%.4g,%.3f,%.3f,%.3f\n" % (size, threads, fluid, beads,
    len(m), wall / len(m), rate, share("wall_fluid"), share("wall_solid"), share("wall_exchange")))
PY
  done
done
echo "wrote $csv"
