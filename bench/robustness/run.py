#!/usr/bin/python3
"""The robustness matrix: every scene with a fluid, on the solver's defaults, at several
resolutions.

Each scene of configs/validation/ and tests/stability/scenes/ that has a `fluid` section is run
with `cosim` after its numerical keys are removed (NUMERICAL below: the formulation is the
solver's, the scene keeps its geometry, materials, resolution, time and physics choices), at 1x,
2x and 4x its resolution in 2D and 1x and 2x in 3D (the fluid's particle spacing divided; the
solids stay as they are). For every run it records whether it reached its end or where and why
it stopped, the volume error (the largest mean interior density error of any step), the peak
speed where the answer is still water, the error against the case's reference where it has
one, and the wall time, and checks each against the case's bound (BOUNDS): the validation
tolerance of docs/validation.md, 0.5 % for the volume, and for still water 0.01 sqrt(g H) from
the lattice, 0.05 sqrt(g H) after the first 0.1 s from a disordered lattice.

  bench/robustness/run.py                        the whole matrix (hours on 2 cores)
  bench/robustness/run.py --max-refinement 2 --jobs 2      the 1x and 2x cells
  bench/robustness/run.py --cases still_water,isph_dam_break
  bench/robustness/run.py --only still_water@8 --check    one run; exit 1 if a bound fails

Writes bench/results/robustness/<scene>@<refinement>/ (the run folders), and, for the whole
set run, bench/results/robustness.csv and bench/results/robustness.md (the table of
docs/validation.md). ctest's robustness.* run a few of these with --only and --check.
"""
import argparse
import concurrent.futures
import csv
import glob
import math
import os
import subprocess
import sys
import time

import numpy as np
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import references  # noqa: E402

COSIM = os.path.join(os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin")), "cosim")
G = 9.81

# The keys that choose numerics rather than physics: a scene of the matrix runs without them.
NUMERICAL = [
    "fluid.kernel", "fluid.smoothing_ratio", "fluid.adaptive_smoothing", "fluid.relaxation",
    "fluid.relaxation_time", "fluid.free_surface_threshold", "fluid.cfl", "fluid.max_speed",
    "fluid.shifting", "fluid.shifting_distance", "fluid.pressure_gradient", "fluid.wall_pressure",
    "fluid.surface_pressure", "fluid.boundary_layers", "fluid.ppe", "fluid.porosity_smoothing",
    "fluid.porous_face_width", "fluid.interaction.coupling_width",
    "fluid.interaction.initial_relaxation_iterations",
    "fluid.interaction.initial_relaxation_tolerance", "fluid.interaction.porosity_min",
]

# Resolutions per scene (refinement factors of the fluid spacing); still water also at 8x, the
# 160 rows of the still-water criterion.
REFINEMENTS = {2: [1, 2, 4], 3: [1, 2]}
EXTRA = {"still_water": [8]}

# Scenes whose answer is still water: the peak speed is bounded, from `after` s on, by a
# fraction of sqrt(g H).
STILL = {
    "still_water": (0.0, 0.01),
    "still_water_disordered": (0.1, 0.05),
    "isph_hydrostatic": (0.0, 0.01),
}


def reference_of(name, scene):
    """(error function, label, bound) of the case's reference, or None."""
    if name == "isph_dam_break":
        return references.dam_break_error, "front, mean of |x/x_MM - 1|", 0.10
    if name == "isph_hydrostatic":
        return references.hydrostatic_error, "RMS pressure error / rho g H", 0.01
    if name == "isph_gate_force":
        return references.gate_force_error, "gate force / (rho g H^2 / 2) - 1", 0.05
    if name == "isph_porous_dam_break":
        return references.porous_dam_break_error, "worst RMS profile (m)", 0.02
    if name.startswith("isph_porous_seepage"):
        return references.seepage_error, "fall / the model's ODE - 1", 0.10
    if name == "coupled_settling_sphere":
        return references.settling_error, "terminal speed / Schiller-Naumann - 1", 0.05
    if name == "coupled_packed_bed":
        return references.packed_bed_error, "pressure gradient / Ergun - 1", 0.10
    return None


def drop_key(tree, dotted):
    *path, last = dotted.split(".")
    node = tree
    for k in path:
        if not isinstance(node, dict) or k not in node:
            return False
        node = node[k]
    return isinstance(node, dict) and node.pop(last, None) is not None


def scenes():
    """(name, path) of every scene with a fluid section."""
    out = []
    for folder in ("configs/validation", "tests/stability/scenes"):
        for path in sorted(glob.glob(os.path.join(ROOT, folder, "*.yaml"))):
            if "fluid" in yaml.safe_load(open(path)):
                out.append((os.path.basename(path)[:-5], path))
    return out


def set_key(tree, dotted, value):
    *path, last = dotted.split(".")
    node = tree
    for k in path:
        node = node.setdefault(k, {})
    node[last] = value


def prepared(path, refinement, settings=()):
    """The scene without its numerical keys, refined, with `settings` ((key, value) pairs: an
    experiment on the formulation) set; and the keys removed."""
    scene = yaml.safe_load(open(path))
    removed = [k for k in NUMERICAL if drop_key(scene, k)]
    for key, value in settings:
        set_key(scene, key, value)
    scene["fluid"]["particle_spacing"] = scene["fluid"]["particle_spacing"] / refinement
    scene.setdefault("output", {})["progress"] = "off"
    scene["checkpoint"] = {"interval": 1e9}  # the matrix never resumes
    return scene, removed


def first_error(log):
    for line in open(log):
        if "[error]" in line:
            return line.split("[error] ", 1)[-1].strip()
    return "see " + log


def run(name, path, refinement, out, reuse, settings=()):
    """One cell of the matrix: a dict of its figures and its verdict."""
    scene, removed = prepared(path, refinement, settings)
    folder = os.path.join(out, "%s@%d" % (name, refinement))
    text = yaml.safe_dump(scene, sort_keys=False)
    scene_path, log = folder + ".yaml", folder + ".log"
    done = folder + ".done"
    if not (reuse and os.path.exists(done) and os.path.exists(scene_path)
            and open(scene_path).read() == text):
        os.makedirs(out, exist_ok=True)
        with open(scene_path, "w") as f:
            f.write(text)
        start = time.monotonic()
        with open(log, "w") as f:
            status = subprocess.call([COSIM, scene_path, "--output", folder, "--overwrite"],
                                     stdout=f, stderr=subprocess.STDOUT)
        with open(done, "w") as f:
            f.write("%d %r\n" % (status, time.monotonic() - start))
    status, wall = open(done).read().split()
    row = {"scene": name, "dimension": scene["dimension"], "refinement": refinement,
           "spacing_m": scene["fluid"]["particle_spacing"], "removed": " ".join(removed),
           "wall_s": round(float(wall), 1)}
    metrics_path = os.path.join(folder, "metrics.csv")
    m = None
    if os.path.exists(metrics_path) and os.path.getsize(metrics_path) > 0:
        m = np.atleast_1d(np.genfromtxt(metrics_path, delimiter=",", names=True))
    reached = float(m["time"][-1]) if m is not None and m.size else 0.0
    row["completed"] = int(status) == 0
    row["stopped"] = "" if row["completed"] else "t = %.4g s: %s" % (reached, first_error(log))
    row["particles"] = int(m["fluidppe_unknowns"].max()) if m is not None and m.size else 0
    row["volume_error"] = float(np.abs(m["fluiddensity_error_mean"]).max()) if m is not None and m.size else math.nan
    row["peak_still_speed"] = math.nan
    row["still_bound"] = math.nan
    if name in STILL and m is not None and m.size:
        after, fraction = STILL[name]
        depth = max(r["max"][-1] for r in scene["fluid"]["regions"])
        row["peak_still_speed"] = float(m["fluidmax_speed"][m["time"] > after + 1e-12].max())
        row["still_bound"] = fraction * math.sqrt(G * depth)
    row["reference"], row["error"], row["error_bound"] = "", math.nan, math.nan
    ref = reference_of(name, scene)
    if ref and row["completed"]:
        function, label, bound = ref
        row["reference"], row["error_bound"] = label, bound
        row["error"] = function(folder, scene)
    failures = []
    if not row["completed"]:
        failures.append("stopped")
    if not row["volume_error"] <= 0.005:
        failures.append("volume")
    if not math.isnan(row["still_bound"]) and not row["peak_still_speed"] < row["still_bound"]:
        failures.append("still water moves")
    if not math.isnan(row["error_bound"]) and not row["error"] < row["error_bound"]:
        failures.append("reference")
    row["passed"] = not failures
    row["failures"] = ", ".join(failures)
    return row


def describe(row):
    if not row["completed"]:
        text = "stopped at " + row["stopped"]
    else:
        text = "completed"
    figures = ["volume %.2f %%" % (100 * row["volume_error"])]
    if not math.isnan(row["peak_still_speed"]):
        figures.append("still %.3g m/s (bound %.3g)" % (row["peak_still_speed"], row["still_bound"]))
    if not math.isnan(row["error"]):
        figures.append("%s %.3g (bound %g)" % (row["reference"], row["error"], row["error_bound"]))
    return "%s@%d: %s, %s, %.0f s; %s" % (row["scene"], row["refinement"], text, ", ".join(figures),
                                          row["wall_s"], "passed" if row["passed"] else
                                          "FAILED (" + row["failures"] + ")")


def markdown(rows):
    lines = ["| scene | dx (m) | particles | result | volume error | still water (m/s) | "
             "reference | wall s |", "|---|---|---|---|---|---|---|---|"]
    for r in rows:
        result = "completed" if r["completed"] else "stopped at " + r["stopped"].split(":")[0]
        if not r["passed"]:
            result += " **(%s)**" % r["failures"]
        still = ("%.2g (< %.2g)" % (r["peak_still_speed"], r["still_bound"])
                 if not math.isnan(r["peak_still_speed"]) else "")
        ref = "%.3g (< %g)" % (r["error"], r["error_bound"]) if not math.isnan(r["error"]) else ""
        lines.append("| %s %dx | %.4g | %d | %s | %.2f %% | %s | %s | %.0f |" % (
            r["scene"], r["refinement"], r["spacing_m"], r["particles"], result,
            100 * r["volume_error"], still, ref, r["wall_s"]))
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--cases", default="", help="comma-separated scene names (default all)")
    parser.add_argument("--only", default="",
                        help="comma-separated SCENE@REFINEMENT cells instead of the matrix")
    parser.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "robustness"))
    parser.add_argument("--reuse", action="store_true", help="keep finished runs of unchanged scenes")
    parser.add_argument("--check", action="store_true", help="exit 1 when a cell fails a bound")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="set a scene key in every cell (an experiment, not the matrix)")
    parser.add_argument("--max-refinement", type=int, default=8,
                        help="leave out the cells finer than this factor (2: the 1x and 2x cells)")
    parser.add_argument("--jobs", type=int, default=1,
                        help="cells run side by side (each cosim on OMP_NUM_THREADS threads)")
    args = parser.parse_args()
    if not os.path.exists(COSIM):
        sys.exit("robustness: %s is missing: build first (scripts/build)" % COSIM)
    known = dict(scenes())
    cells = []
    if args.only:
        for cell in args.only.split(","):
            name, _, factor = cell.partition("@")
            if name not in known:
                sys.exit("robustness: unknown scene '%s'; scenes are %s" % (name, ", ".join(known)))
            cells.append((name, int(factor or 1)))
    else:
        chosen = [c for c in args.cases.split(",") if c] or list(known)
        for name in chosen:
            if name not in known:
                sys.exit("robustness: unknown scene '%s'; scenes are %s" % (name, ", ".join(known)))
            dim = yaml.safe_load(open(known[name]))["dimension"]
            cells += [(name, f) for f in REFINEMENTS[dim] + EXTRA.get(name, [])
                      if f <= args.max_refinement]
    with concurrent.futures.ThreadPoolExecutor(max_workers=max(1, args.jobs)) as pool:
        settings = [(k, yaml.safe_load(v)) for k, _, v in (s.partition("=") for s in args.set)]
        futures = [pool.submit(run, name, known[name], factor, args.out, args.reuse, settings)
                   for name, factor in cells]
        for future in concurrent.futures.as_completed(futures):
            print(describe(future.result()), flush=True)
    rows = [f.result() for f in futures]
    if not args.only:
        results = os.path.dirname(args.out.rstrip("/"))
        with open(os.path.join(results, "robustness.csv"), "w", newline="") as f:
            w = csv.DictWriter(f, fieldnames=list(rows[0]))
            w.writeheader()
            w.writerows(rows)
        with open(os.path.join(results, "robustness.md"), "w") as f:
            f.write(markdown(rows))
    failed = [r for r in rows if not r["passed"]]
    print("robustness: %d of %d cells passed" % (len(rows) - len(failed), len(rows)))
    if args.check and failed:
        sys.exit(1)


if __name__ == "__main__":
    main()
