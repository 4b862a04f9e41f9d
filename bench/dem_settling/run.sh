#!/usr/bin/env bash
# DEM throughput: 10k and 50k beads, 2D and 3D, 1 and 2 threads -> bench/results/dem_settling.csv.
# Runs LIGGGHTS on the same case when the Debian package is installed (compare_liggghts.py).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
bin="$root/build/bin/dem_settling"
out="$root/bench/results"
mkdir -p "$out"
csv="$out/dem_settling.csv"
rm -f "$csv"
for threads in 1 2; do
  "$bin" --dim 3 --nx 25 --ny 25 --nz 16 --threads $threads --csv "$csv"   # 10k
  "$bin" --dim 3 --nx 50 --ny 50 --nz 20 --threads $threads --csv "$csv"   # 50k
  "$bin" --dim 2 --nx 100 --ny 100 --threads $threads --csv "$csv"         # 10k
  "$bin" --dim 2 --nx 250 --ny 200 --threads $threads --csv "$csv"         # 50k
done
# The energy check at full size: 10k elastic frictionless beads, 1e5 steps.
"$bin" --elastic --dim 3 --nx 22 --ny 22 --nz 21 --steps 100000 --threads 2  # default 20 per contact
# Side by side with LIGGGHTS on the settled bed (10k and 50k, 1 and 2 threads / ranks, pairs
# back to back) -> bench/results/dem_vs_liggghts.csv; says so and goes on when it is missing.
# (run_dem_bench.sh is the peers' whole shared protocol, LAMMPS included, for hours.)
python3 "$root/bench/dem_settling/compare_liggghts.py" --pairs "${PAIRS:-3}"
echo "results: $csv"
