#!/usr/bin/env bash
# PPE cost against size, per solver: the 2D dam break of bench/fluid_scaling at about 10k, 40k
# and 160k particles (N to 16N) and a 3D one at 8k and 64k (N to 8N), STEPS steps each (default
# 10) on one thread, with cg_ic (Eigen's incomplete-Cholesky CG, the default), cg_amg (CG with
# hypre BoomerAMG) and cholmod (direct). Prints CG iterations and PPE solve seconds per step
# against the unknowns; writes bench/results/ppe_solvers.csv.
# SOLVERS="cg_ic cg_amg" and SIZES="2d_10k 2d_40k" pick a subset.
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/ppe_solvers"
mkdir -p "$out"
steps=${STEPS:-10}
solvers=${SOLVERS:-"cg_ic cg_amg cholmod"}
sizes=${SIZES:-"2d_10k 2d_40k 2d_160k 3d_8k 3d_64k"}
scene() {  # name solver
  local size=$1 solver=$2 dx dim
  case $size in
    2d_10k) dim=2 dx=0.001414 ;;
    2d_40k) dim=2 dx=0.000707 ;;
    2d_160k) dim=2 dx=0.000354 ;;
    3d_8k) dim=3 dx=0.005 ;;  # the region must be whole spacings across the tank's depth
    3d_64k) dim=3 dx=0.0025 ;;
  esac
  local end
  end=$(/usr/bin/python3 -c "print($steps * 2e-4)")
  if [ "$dim" = 2 ]; then
    cat <<YAML
dimension: 2
gravity: [0, -9.81]
time: {end: $end, dt: 2.0e-4}
geometry:
  tank: {min: [0, 0], max: [0.6, 0.3]}
fluid:
  executable: isph
  particle_spacing: $dx
  regions: [{min: [0, 0], max: [0.1, 0.2]}]
  ppe: {solver: $solver, tolerance: 1.0e-6, max_iterations: 5000}
coupling: {timeout: 600}  # a direct 3D solve at 64k takes about a minute
output: {progress: off}
YAML
  else
    cat <<YAML
dimension: 3
gravity: [0, 0, -9.81]
time: {end: $end, dt: 2.0e-4}
geometry:
  tank: {min: [0, 0, 0], max: [0.6, 0.05, 0.3]}
fluid:
  executable: isph
  particle_spacing: $dx
  regions: [{min: [0, 0, 0], max: [0.1, 0.05, 0.2]}]
  ppe: {solver: $solver, tolerance: 1.0e-6, max_iterations: 5000}
coupling: {timeout: 600}  # a direct 3D solve at 64k takes about a minute
output: {progress: off}
YAML
  fi
}
for size in $sizes; do
  for solver in $solvers; do
    name="${size}_$solver"
    scene "$size" "$solver" > "$out/$name.yaml"
    echo "running $name" >&2
    OMP_NUM_THREADS=1 "$root/build/bin/cosim" "$out/$name.yaml" --output "$out/$name" --overwrite \
      >/dev/null 2>&1 || echo "  $name failed: see $out/$name" >&2
  done
done
/usr/bin/python3 - "$out" <<'PY'
import csv, glob, os, sys
import numpy as np
out = sys.argv[1]
rows = []
for run in sorted(glob.glob(os.path.join(out, "*"))):
    metrics = os.path.join(run, "metrics.csv")
    if not os.path.isdir(run) or not os.path.exists(metrics):
        continue
    m = np.genfromtxt(metrics, delimiter=",", names=True)
    name = os.path.basename(run)
    size, solver = name.split("_", 2)[:2], name.split("_", 2)[2]
    steps = len(m) - 1  # the first step includes start-up
    rows.append(dict(case="_".join(size), solver=solver, unknowns=int(m["fluidppe_unknowns"].max()),
                     steps=steps, iterations=m["fluidppe_iterations"][1:].mean(),
                     solve_s_per_step=m["fluidseconds_ppe_solve"][1:].mean(),
                     assembly_s_per_step=m["fluidseconds_ppe_assembly"][1:].mean(),
                     step_s=m["wall_fluid"][1:].mean()))
rows.sort(key=lambda r: (r["case"][:2], r["solver"], r["unknowns"]))
print("%-8s %-8s %9s %10s %14s %10s" % ("case", "solver", "unknowns", "iterations", "solve s/step", "step s"))
for r in rows:
    print("%-8s %-8s %9d %10.0f %14.4f %10.4f" % (r["case"], r["solver"], r["unknowns"], r["iterations"],
                                               r["solve_s_per_step"], r["step_s"]))
# Growth of the solve time from the smallest to the largest case of each solver and dimension.
for dim in ("2d", "3d"):
    for solver in sorted({r["solver"] for r in rows}):
        sel = [r for r in rows if r["case"].startswith(dim) and r["solver"] == solver]
        if len(sel) >= 2:
            a, b = sel[0], sel[-1]
            ratio_n = b["unknowns"] / a["unknowns"]
            print("%s %-8s N x%.1f: solve time x%.1f, iterations x%.1f" % (
                dim, solver, ratio_n, b["solve_s_per_step"] / a["solve_s_per_step"],
                b["iterations"] / max(a["iterations"], 1)))
if rows:
    with open(os.path.join(out, "..", "ppe_solvers.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
PY
