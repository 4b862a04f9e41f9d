#!/usr/bin/env bash
# Angle of repose by the fixed-funnel method: the 2D scene of validation.dem.Pile (and its two
# variants) and the 3D scene, results appended to bench/results/dem_pile.csv.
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
for scene in "$v/dem_pile.yaml" "$tmp/dem_pile_seed8.yaml" "$tmp/dem_pile_mu05.yaml" \
  "$v/dem_pile_3d.yaml" "$tmp/dem_pile_3d_mu05.yaml"; do
  "$root/build/bin/dem_pile" "$scene" --threads "${THREADS:-2}" --csv "$out/dem_pile.csv"
done
