#!/usr/bin/env bash
# Angle of repose by the fixed-funnel method: the 2D scene of validation.dem.Pile (and its two
# variants) and the 3D scene (and its frictional variant), results appended to
# bench/results/dem_pile.csv; the figures docs/figures/pile_2d.png and pile_3d.png. About 25
# minutes on 2 cores (the 3D pours take 4-8 minutes each), plus 16 pours of the 2D scene over
# seeds (about 4 minutes) and seven of the 3D scene (about 30 minutes).
set -euo pipefail
root="$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)"
out="$root/bench/results"
mkdir -p "$out"
v="$root/configs/validation"
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
sed 's/seed: 7/seed: 8/' "$v/dem_pile.yaml" > "$tmp/dem_pile_seed8.yaml"
sed 's/friction: 0.2, rolling_friction: 0.05/friction: 0.5, rolling_friction: 0.1/' \
  "$v/dem_pile.yaml" > "$tmp/dem_pile_mu05.yaml"
sed 's/friction: 0.2, rolling_friction: 0.05/friction: 0.5, rolling_friction: 0.1/' \
  "$v/dem_pile_3d.yaml" > "$tmp/dem_pile_3d_mu05.yaml"
pile() { "$root/build/bin/dem_pile" "$@" --threads "${THREADS:-2}" --csv "$out/dem_pile.csv"; }
pile "$v/dem_pile.yaml" --beads "$out/dem_pile_2d_beads.csv"
pile "$tmp/dem_pile_seed8.yaml"
pile "$tmp/dem_pile_mu05.yaml"
pile "$v/dem_pile_3d.yaml" --beads "$out/dem_pile_3d_beads.csv"
pile "$tmp/dem_pile_3d_mu05.yaml"
"$root/scripts/plot" heap "$out/dem_pile_2d_beads.csv" --scene "$v/dem_pile.yaml" \
  -o "$root/docs/figures/pile_2d.png"
"$root/scripts/plot" heap "$out/dem_pile_3d_beads.csv" --scene "$v/dem_pile_3d.yaml" \
  -o "$root/docs/figures/pile_3d.png"
# The 2D heap of 700 discs is granular (one pour's flanks differ by several degrees): the angle
# over SEEDS pours (default 16), with its standard error, in bench/results/dem_pile_seeds.csv.
rm -f "$out/dem_pile_seeds.csv"
for seed in $(seq 1 "${SEEDS:-16}"); do
  sed "s/seed: 7}/seed: $seed}/" "$v/dem_pile.yaml" > "$tmp/dem_pile_seed_$seed.yaml"
  "$root/build/bin/dem_pile" "$tmp/dem_pile_seed_$seed.yaml" --threads "${THREADS:-2}" \
    --csv "$out/dem_pile_seeds.csv"
done
# The 3D heap over SEEDS_3D more pours (default 6, 3-6 minutes each; with the scene's own, seed
# 7, seven), in bench/results/dem_pile_3d_seeds.csv.
rm -f "$out/dem_pile_3d_seeds.csv"
for seed in $(seq 1 "${SEEDS_3D:-6}"); do
  sed "s/seed: 7}/seed: $seed}/" "$v/dem_pile_3d.yaml" > "$tmp/dem_pile_3d_seed_$seed.yaml"
  "$root/build/bin/dem_pile" "$tmp/dem_pile_3d_seed_$seed.yaml" --threads "${THREADS:-2}" \
    --csv "$out/dem_pile_3d_seeds.csv"
done
python3 - "$out/dem_pile_seeds.csv" "$out/dem_pile_3d_seeds.csv" "$out/dem_pile.csv" <<'PY'
import csv, math, sys
# The 3D scene's own pour (seed 7) is the last 3D row of dem_pile.csv.
scene_pour = [r for r in csv.DictReader(open(sys.argv[3]))
              if r["scene"].endswith("dem_pile_3d.yaml")][-1:]
for label, path, more in (("2D", sys.argv[1], []), ("3D", sys.argv[2], scene_pour)):
    a = [float(r["angle_deg"]) for r in list(csv.DictReader(open(path))) + more]
    m = sum(a) / len(a)
    sd = math.sqrt(sum((x - m) ** 2 for x in a) / (len(a) - 1)) if len(a) > 1 else float("nan")
    print("%s angle of repose over %d pours: mean %.1f deg, standard deviation %.1f, standard "
          "error %.1f, range %.1f-%.1f" % (label, len(a), m, sd, sd / math.sqrt(len(a)), min(a),
                                           max(a)))
PY
