#!/usr/bin/python3
"""What simulating only the named effects saves: the same scene with and without the terms it
does not need, through cosim, with the time per term from metrics.csv.

  fluid  the Martin & Moyce dam break at dx = a/40 (configs/validation/isph_dam_break.yaml):
         over-specified (viscosity, Smagorinsky turbulence, a porous zone of porosity 1 over
         the whole tank: the log warns), as written (viscosity), and minimal (no viscosity);
         the front error against Martin & Moyce shows what the terms change
  dem    the elastic gas of 1000 beads (configs/validation/dem_elastic_gas.yaml, 0.05 s) with
         rotation switched on (frictionless: no torque, so the same trajectories) against the
         scene as written (no rotation)

Writes bench/results/effects_saving.csv.
"""
import csv
import importlib.util
import os

import numpy as np

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
spec = importlib.util.spec_from_file_location("accuracy_cost", os.path.join(ROOT, "bench", "accuracy_cost", "run.py"))
sweep = importlib.util.module_from_spec(spec)
spec.loader.exec_module(sweep)
OUT = os.path.join(ROOT, "bench", "results", "effects_saving")

FLUID = "configs/validation/isph_dam_break.yaml"
DEM = "configs/validation/dem_elastic_gas.yaml"
CASES = [
    ("fluid", "over-specified", FLUID, {"fluid.particle_spacing": 0.0025, "fluid.smagorinsky": 0.12,
                                        "fluid.porous_zones": [{"min": [0, 0], "max": [0.6, 0.3],
                                                                "porosity": 1.0, "d50": 0.01}]}),
    ("fluid", "as written", FLUID, {"fluid.particle_spacing": 0.0025}),
    ("fluid", "minimal", FLUID, {"fluid.particle_spacing": 0.0025, "fluid.viscosity": False}),
    # Rotation without friction: no torque, the same trajectories, only the spins' cost.
    ("dem", "with rotation", DEM, {"time.end": 0.05, "solid.rotation": True}),
    ("dem", "as written", DEM, {"time.end": 0.05}),
]


def main():
    rows = []
    for part, variant, base, overrides in CASES:
        folder = os.path.join(OUT, "%s_%s" % (part, variant.replace(" ", "_")))
        wall, stepping, rss, steps, scene = sweep.run_scene(base, overrides, folder)
        m = np.atleast_1d(np.genfromtxt(os.path.join(folder, "metrics.csv"), delimiter=",", names=True))
        prefix = "fluidterm_seconds" if part == "fluid" else "solidterm_evaluations"
        terms = {n[len(prefix):]: m[n].sum() for n in m.dtype.names if n.startswith(prefix)}
        error = sweep.dam_break_error(folder, scene) if part == "fluid" else float("nan")
        # The partner's own compute time: the orchestrator's exchange is the same in each.
        compute = float(m["wall_fluid" if part == "fluid" else "wall_solid"].sum())
        row = dict(part=part, variant=variant, steps=steps, stepping_s=stepping, compute_s=compute,
                   ms_per_step=1000 * compute / steps, front_error=error,
                   terms="; ".join("%s %.3g%s" % (k, v, " s" if part == "fluid" else "")
                                   for k, v in terms.items()))
        rows.append(row)
        print("%-5s %-28s %5d steps  %7.3f ms of compute per step  front error %s  terms: %s" % (
            part, variant, steps, row["ms_per_step"],
            "%.4f" % error if part == "fluid" else "-", row["terms"]), flush=True)
    for part in ("fluid", "dem"):
        sel = [r for r in rows if r["part"] == part]
        slowest = max(sel, key=lambda r: r["ms_per_step"])
        for r in sel:
            if r is not slowest:
                print("%s: %s saves %.0f %% of the time per step against %s" % (
                    part, r["variant"], 100 * (1 - r["ms_per_step"] / slowest["ms_per_step"]),
                    slowest["variant"]))
    with open(os.path.join(ROOT, "bench", "results", "effects_saving.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)


if __name__ == "__main__":
    main()
