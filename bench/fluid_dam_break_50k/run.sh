#!/usr/bin/env bash
# The fluid's speed case: the Martin & Moyce dam break (configs/validation/isph_dam_break.yaml)
# at dx = a/160 (51,200 particles) with cg_amg, run with cosim to t = END (default 0.19 s,
# T = t sqrt(2g/a) = 2.66). Prints, in the units the peer codes are compared in: steps and wall
# seconds per simulated second (and per unit of T, the same for every column width), particle-
# steps per second, the share of the PPE solve, the CG iterations, the front error against
# Martin & Moyce at T = 1.22 / 2.00 / 2.55 (those the run reaches; the experiment's clock less
# its release offset, and raw), the largest mean density error, and the ratio to the
# yardstick (a WCSPH code as fast per step as our loops outside the pressure system, at 50,000
# steps per simulated second at a = 0.1 m); appends a row to
# bench/results/fluid_dam_break_50k.csv. Knobs (each left out of the scene unless given, so
# that a run without them is the solver's defaults):
#   SOLVER, TOL  fluid.ppe.solver and .tolerance (the front does not move between 1e-8 and 1e-4
#                with cg_amg, docs/performance.md)
#   CFL          fluid.cfl
#   SHIFTING     fluid.shifting
#   SMAGORINSKY  fluid.smagorinsky (eddy viscosity)
#   COLUMN       the column width a in m, default 0.1; 0.05715 is Martin & Moyce's 2.25 in.
#                The tank, DX = a/160, END = 0.19 (a / 0.1 m)^0.5 s and the frames scale with
#                it: the run is the same in T and x/a but for the viscosity's share
#   THREADS (default 2), DX, END
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results/fluid_dam_break_50k"
mkdir -p "$out"
tol=${TOL:-default}
solver=${SOLVER:-default}
threads=${THREADS:-2}
column=${COLUMN:-0.1}
scaled() { /usr/bin/python3 -c "print('%.6g' % ($1))"; }
dx=${DX:-$(scaled "$column / 160")}
end=${END:-$(scaled "0.19 * ($column / 0.1) ** 0.5")}
cfl=${CFL:-default}
shifting=${SHIFTING:-default}
smagorinsky=${SMAGORINSKY:-default}
name="dx${dx}_${solver}_tol${tol}_cfl${cfl}_shift${shifting}_sps${smagorinsky}_t${threads}"
# The fluid keys the knobs give, one per line.
knobs=""
[ "$cfl" = default ] || knobs+="  cfl: $cfl"$'\n'
[ "$shifting" = default ] || knobs+="  shifting: $shifting"$'\n'
[ "$smagorinsky" = default ] || knobs+="  smagorinsky: $smagorinsky"$'\n'
ppe=""
[ "$solver" = default ] || ppe+="solver: $solver"
[ "$tol" = default ] || ppe+="${ppe:+, }tolerance: $tol"
[ -z "$ppe" ] || knobs+="  ppe: {$ppe}"$'\n'
[ "$column" = 0.1 ] || name="a${column}_$name"
cat > "$out/$name.yaml" <<YAML
dimension: 2
gravity: [0, -9.81]
time: {end: $end, dt: 1.0e-3}
geometry:
  tank: {min: [0, 0], max: [$(scaled "6 * $column"), $(scaled "3 * $column")]}
fluid:
  executable: isph
  particle_spacing: $dx
${knobs}  regions: [{min: [0, 0], max: [$column, $(scaled "2 * $column")]}]
output: {progress: off, frame_interval: $(scaled "0.01 * ($column / 0.1) ** 0.5")}
checkpoint: {interval: 10}
YAML
OMP_NUM_THREADS=$threads "$root/build/bin/cosim" "$out/$name.yaml" --output "$out/$name" \
  --overwrite >"$out/$name.log" 2>&1
/usr/bin/python3 - "$out/$name" "$dx" "$tol" "$threads" "$root" "$cfl" "$shifting" \
  "$smagorinsky" "$column" "$solver" <<'PY'
import csv, os, sys
import numpy as np
run, dx, tol, threads, root, cfl, shifting, smagorinsky = (
    sys.argv[1], float(sys.argv[2]), sys.argv[3], sys.argv[4], sys.argv[5], sys.argv[6],
    sys.argv[7], sys.argv[8])
sys.path.insert(0, os.path.join(root, "scripts"))
import run_frames
m = np.genfromtxt(os.path.join(run, "metrics.csv"), delimiter=",", names=True)
a, g = float(sys.argv[9]), 9.81
simulated = m["time"][-1]
wall = m["wall_step"].sum()
n = int(m["fluidppe_unknowns"].max())
fronts = []
for t, path in run_frames.frames(run, "fluid"):
    x, _, keep = run_frames.read_frame(path)
    fronts.append((t * np.sqrt(2 * g / a), (x[keep][:, 0].max() + 0.5 * dx) / a))
fronts = np.array(fronts)
ref = run_frames.MARTIN_MOYCE_FRONTS
offset = run_frames.MARTIN_MOYCE_RELEASE_OFFSET
errors = run_frames.martin_moyce_errors(fronts, offset)
raw = run_frames.martin_moyce_errors(fronts, 0.0)
row = {
    "column_m": a, "dx_m": dx, "ppe_solver": sys.argv[10], "ppe_tolerance": tol, "cfl": cfl, "shifting": shifting,
    "smagorinsky": smagorinsky, "threads": threads,
    "ppe_unknowns": n,
    "simulated_s": round(simulated, 4), "steps": len(m), "wall_s": round(wall, 1),
    "steps_per_simulated_s": round(len(m) / simulated),
    "wall_s_per_simulated_s": round(wall / simulated),
    # per unit of T = t sqrt(2g/a): the same for every column width at a given a/dx
    "steps_per_T": round(len(m) / (simulated * np.sqrt(2 * g / a))),
    "wall_s_per_T": round(wall / (simulated * np.sqrt(2 * g / a)), 2),
    "particle_steps_per_s": round(n * len(m) / wall),
    "ppe_solve_share": round(m["fluidseconds_ppe_solve"].sum() / wall, 3),
    "cg_iterations_mean": round(m["fluidppe_iterations"].mean(), 1),
    "density_error_max_mean": round(float(np.abs(m["fluiddensity_error_mean"]).max()), 4),
}
# The yardstick: a WCSPH code as fast per step as our loops outside the pressure system
# (neighbour search, kernel sums, the other terms), at 50,000 steps per simulated second at
# a = 0.1 m, that is 3,570 per unit of T (its step scales with h / c0, and c0 with sqrt(g a)).
wcsph_step = (m["fluidseconds_neighbours"].sum() + m["fluidseconds_other"].sum()) / len(m)
row["wcsph_like_ours_wall_s_per_T"] = round(3570 * wcsph_step, 2)
row["over_wcsph_like_ours"] = round(row["wall_s_per_T"] / row["wcsph_like_ours_wall_s_per_T"], 3)
for T in ref:
    row["front_error_T%.2f_pct" % T] = round(errors[T], 1) if T in errors else ""
for T in ref:
    row["raw_front_error_T%.2f_pct" % T] = round(raw[T], 1) if T in raw else ""
print("dam break a = %g m, %d PPE unknowns, solver %s, tolerance %s, CFL %s, shifting %s, Smagorinsky %s, "
      "%s threads: %.0f steps and %.0f wall s per simulated s (%.0f steps and %.2f wall s per unit "
      "of T), %.3g particle-steps/s, PPE solve %.0f %% (%.1f CG iterations)" %
      (a, n, sys.argv[10], tol, cfl, shifting, smagorinsky, threads, row["steps_per_simulated_s"],
       row["wall_s_per_simulated_s"], row["steps_per_T"], row["wall_s_per_T"],
       row["particle_steps_per_s"], 100 * row["ppe_solve_share"], row["cg_iterations_mean"]))
print("front against Martin & Moyce (its clock less the release offset %g): " % offset +
      ", ".join("T = %.2f %+.1f %% (raw %+.1f %%)" % (T, e, raw[T]) for T, e in errors.items()) +
      "; largest mean density error %.2f %%" % (100 * row["density_error_max_mean"]))
print("a WCSPH code as fast per step as our loops outside the pressure system (%.1f ms here), "
      "at 50,000 steps per simulated second at a = 0.1 m (3,570 per unit of T): "
      "%.1f wall s per unit of T; ours %.3f of it (the target: at most 1/3); "
      "bench/fluid_dam_break_50k/wcsph_pysph.py times a real one (PySPH)" %
      (1e3 * wcsph_step, row["wcsph_like_ours_wall_s_per_T"], row["over_wcsph_like_ours"]))
path = os.path.join(os.path.dirname(run), "..", "fluid_dam_break_50k.csv")
old_rows = []
if os.path.exists(path):  # rows of earlier runs keep their values; new columns stay empty there
    with open(path) as f:
        old_rows = list(csv.DictReader(f))
    for r in old_rows:  # the oldest rows hold the raw-clock error only
        for T in ref:
            key = "front_error_T%.2f_pct" % T
            if "raw_" + key not in r:
                r["raw_" + key], r[key] = r.get(key, ""), ""
with open(path, "w") as f:
    w = csv.DictWriter(f, fieldnames=list(row), extrasaction="ignore", restval="")
    w.writeheader()
    w.writerows(old_rows + [row])
PY
