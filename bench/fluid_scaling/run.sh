#!/usr/bin/env bash
# ISPH cost against size: the dam break of configs/validation/isph_dam_break.yaml at
# ~40k and ~160k particles in 2D and 125k in 3D, 20 steps each, on 1 and 2 threads.
# Prints particle-steps per second, the share of neighbour search, PPE assembly, PPE solve
# and the rest, and the CG iterations; writes bench/results/fluid_scaling.csv.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/fluid_scaling"
mkdir -p "$out"
steps=${STEPS:-20}
scene() {  # name dimension dx
  local name=$1 dim=$2 dx=$3
  if [ "$dim" = 2 ]; then
    cat > "$out/$name.yaml" <<YAML
dimension: 2
gravity: [0, -9.81]
time: {end: $(python3 -c "print($steps * 2e-4)"), dt: 2.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.6, 0.3]}
fluid:
  executable: isph
  particle_spacing: $dx
  regions: [{min: [0, 0], max: [0.1, 0.2]}]
output: {progress: off}
YAML
  else
    cat > "$out/$name.yaml" <<YAML
dimension: 3
gravity: [0, 0, -9.81]
time: {end: $(python3 -c "print($steps * 2e-4)"), dt: 2.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.6, 0.05, 0.3]}
fluid:
  executable: isph
  particle_spacing: $dx
  regions: [{min: [0, 0, 0], max: [0.1, 0.05, 0.2]}]
output: {progress: off}
YAML
  fi
}
scene dam2d_40k 2 0.000707
scene dam2d_160k 2 0.000354
scene dam3d_125k 3 0.002  # whole spacings across the tank's depth (0.05 m)
for threads in 1 2; do
  for name in dam2d_40k dam2d_160k dam3d_125k; do
    OMP_NUM_THREADS=$threads "$root/build/bin/cosim" "$out/$name.yaml" --output "$out/${name}_t$threads" >/dev/null 2>&1
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, os, sys
import numpy as np
out = sys.argv[1]
rows = []
names = ("dam2d_40k", "dam2d_160k", "dam3d_125k")  # the runs above; older folders are ignored
for run in sorted(p for p in glob.glob(os.path.join(out, "*_t[12]"))
                  if os.path.basename(p).rsplit("_", 1)[0] in names):
    m = np.genfromtxt(os.path.join(run, "metrics.csv"), delimiter=",", names=True)
    n = int(m["fluidppe_unknowns"].max())
    wall = m["wall_fluid"][1:].sum()  # the first step includes start-up
    steps = len(m) - 1
    share = lambda k: 100 * m[k][1:].sum() / wall
    row = dict(run=os.path.basename(run), unknowns=n, steps=steps, seconds_per_step=wall / steps,
               particle_steps_per_s=n * steps / wall, neighbours=share("fluidseconds_neighbours"),
               assembly=share("fluidseconds_ppe_assembly"), solve=share("fluidseconds_ppe_solve"),
               other=share("fluidseconds_other"), iterations=m["fluidppe_iterations"][1:].mean())
    rows.append(row)
    print("%-16s %7d unknowns  %.3f s/step  %.3g particle-steps/s  neighbours %.0f %%  assembly %.0f %%"
          "  solve %.0f %%  other %.0f %%  CG iterations %.0f" % tuple(row[k] for k in
          ("run", "unknowns", "seconds_per_step", "particle_steps_per_s", "neighbours", "assembly",
           "solve", "other", "iterations")))
with open(os.path.join(out, "..", "fluid_scaling.csv"), "w", newline="") as f:
    w = csv.DictWriter(f, fieldnames=list(rows[0]))
    w.writeheader()
    w.writerows(rows)
PY
