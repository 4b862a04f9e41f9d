#!/usr/bin/python3
"""How fast we are: one command for fluid alone, DEM alone and coupled, at two sizes (N and
4N), on 1 and 2 threads.

  fluid    2D dam break (bench/fluid_scaling's tank), 20k and 80k particles, PPE cg_amg
  dem      3D settling bed (bench/dem_settling, shared with LIGGGHTS), 10k and 40k beads
  coupled  glass-bead dam break (configs/glass_bead_dam_break.yaml), 434 + 400 and 1,727 +
           1,600 particles (dx and d halved)

Prints particle-steps per second, the per-phase split, peak memory per particle (resident set
of the largest process over the particles it holds) and how the time per step grows from N to
4N; writes bench/results/performance.csv. STEPS scales the timed steps (default 1).
  bench/performance/run.py [--only fluid,dem,coupled,coupled_50k]
coupled_50k (not in the default set): 43k fluid + 40k beads, 0.04 s (400 steps of time.dt; the
gate rises 27 mm from rest) on 2 threads, for the exchange's share of a coupling step at about
50k + 50k.
"""
import argparse
import csv
import os
import re
import subprocess
import sys

import numpy as np
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import peak_memory  # noqa: E402
BIN = os.path.join(ROOT, "build", "bin")
OUT = os.path.join(ROOT, "bench", "results", "performance")


def run_measured(cmd, threads):
    """Runs cmd with OMP_NUM_THREADS; returns (wall s, peak RSS MiB of the largest process,
    without this script's own: scripts/peak_memory.py)."""
    env = dict(os.environ, OMP_NUM_THREADS=str(threads))
    status, wall, peak, output = peak_memory.run(cmd, env=env, stdout=subprocess.PIPE,
                                                 stderr=subprocess.STDOUT)
    if status != 0:
        sys.exit("performance: %s failed:\n%s" % (" ".join(cmd), output[-2000:]))
    return wall, peak, output


def metrics_of(run):
    m = np.genfromtxt(os.path.join(run, "metrics.csv"), delimiter=",", names=True)
    return m[1:]  # the first step warms up (allocations, first neighbour lists)


def fluid_case(label, dx, threads, steps):
    scene = {
        "dimension": 2, "gravity": [0, -9.81],
        "time": {"end": steps * 2e-4, "dt": 2e-4},
        "geometry": {"tank": {"min": [0, 0], "max": [0.6, 0.3]}},
        "fluid": {"executable": os.path.join(BIN, "isph"), "particle_spacing": dx,
                  "regions": [{"min": [0, 0], "max": [0.1, 0.2]}],
                  "ppe": {"solver": "cg_amg", "tolerance": 1e-6}},
        "output": {"progress": "off"},
    }
    path = os.path.join(OUT, "fluid_%s.yaml" % label)
    yaml.safe_dump(scene, open(path, "w"))
    run = os.path.join(OUT, "fluid_%s_t%d" % (label, threads))
    _, rss, _ = run_measured([os.path.join(BIN, "cosim"), path, "--output", run, "--overwrite"], threads)
    m = metrics_of(run)
    n = int(m["fluidppe_unknowns"].max())
    wall = m["wall_fluid"].sum()
    phases = {k: m["fluidseconds_" + k].sum() / wall for k in ("neighbours", "ppe_assembly", "ppe_solve", "other")}
    split = ", ".join("%s %.0f %%" % (k, 100 * v) for k, v in phases.items())
    return dict(part="fluid", case=label, threads=threads, particles=n, steps=len(m),
                s_per_step=wall / len(m), particle_steps_per_s=n * len(m) / wall,
                mib_per_1k_particles=1000 * rss / n, split=split)


def dem_case(label, nx, ny, nz, threads, steps):
    table = os.path.join(OUT, "dem_rows.csv")
    if os.path.exists(table):
        os.remove(table)
    _, rss, _ = run_measured([os.path.join(BIN, "dem_settling"), "--nx", str(nx), "--ny", str(ny),
                              "--nz", str(nz), "--threads", str(threads), "--steps", str(steps),
                              "--csv", table], threads)
    row = next(csv.DictReader(open(table)))
    n, wall = int(row["particles"]), float(row["wall_s"])
    split = "neighbours %.0f %%, contacts %.0f %%, integration %.0f %%" % tuple(
        100 * float(row[k]) / wall for k in ("neighbours_s", "contacts_s", "integration_s"))
    return dict(part="dem", case=label, threads=threads, particles=n, steps=int(row["steps"]),
                s_per_step=wall / int(row["steps"]), particle_steps_per_s=float(row["particle_steps_per_s"]),
                mib_per_1k_particles=1000 * rss / n, split=split)


def coupled_case(label, scale, threads, steps):
    """`scale`: the fluid spacing and bead diameter divided by it, the bead count times its
    square; the gate rises from the start, on the solvers' defaults."""
    scene = yaml.safe_load(open(os.path.join(ROOT, "configs", "glass_bead_dam_break.yaml")))
    scene["time"]["end"] = steps * scene["time"]["dt"]
    scene["fluid"]["executable"] = os.path.join(BIN, "isph")
    scene["solid"]["executable"] = os.path.join(BIN, "dem")
    scene["geometry"]["gate"]["start_time"] = 0.0
    if scale > 1:
        scene["fluid"]["particle_spacing"] /= scale
        fill = scene["solid"]["fill"][0]
        fill["diameter"] /= scale
        fill["count"] *= scale * scale
    if scale >= 10:
        scene["coupling"]["timeout"] = 600
    scene["output"] = {"progress": "off"}
    scene["checkpoint"] = {"interval": 0}
    path = os.path.join(OUT, "coupled_%s.yaml" % label)
    yaml.safe_dump(scene, open(path, "w"))
    run = os.path.join(OUT, "coupled_%s_t%d" % (label, threads))
    _, rss, _ = run_measured([os.path.join(BIN, "cosim"), path, "--output", run, "--overwrite"], threads)
    m = metrics_of(run)
    log = open(os.path.join(run, "cosim.log")).read()
    n = int(re.search(r"fluid: (\d+) particles", log).group(1)) + \
        int(re.search(r"solid: (\d+) particles", log).group(1))
    wall = m["wall_step"].sum()
    split = "fluid %.0f %%, solid %.0f %%, exchange %.0f %%" % tuple(
        100 * m[k].sum() / wall for k in ("wall_fluid", "wall_solid", "wall_exchange"))
    return dict(part="coupled", case=label, threads=threads, particles=n, steps=len(m),
                s_per_step=wall / len(m), particle_steps_per_s=n * len(m) / wall,
                mib_per_1k_particles=1000 * rss / n, split=split)


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--only", default="fluid,dem,coupled")
    args = parser.parse_args()
    os.makedirs(OUT, exist_ok=True)
    scale = float(os.environ.get("STEPS", "1"))
    parts = args.only.split(",")
    rows = []
    for threads in (1, 2):
        if "fluid" in parts:
            for label, dx in (("20k", 0.001), ("80k", 0.0005)):
                rows.append(fluid_case(label, dx, threads, int(20 * scale)))
        if "dem" in parts:
            for label, dims in (("10k", (25, 25, 16)), ("40k", (40, 40, 25))):
                rows.append(dem_case(label, *dims, threads, int(2000 * scale)))
        if "coupled" in parts:
            for label, size in (("N", 1), ("4N", 2)):
                rows.append(coupled_case(label, size, threads, int(300 * scale)))
        if "coupled_50k" in parts and threads == 2:
            rows.append(dict(coupled_case("50k", 10, threads, int(400 * scale)), part="coupled_50k"))
    print("%-8s %-5s %7s %9s %10s %16s %12s  %s" % ("part", "case", "threads", "particles", "s/step",
                                                   "particle-steps/s", "MiB/1k part.", "split"))
    for r in rows:
        print("%-8s %-5s %7d %9d %10.4g %16.3g %12.2f  %s" % (
            r["part"], r["case"], r["threads"], r["particles"], r["s_per_step"],
            r["particle_steps_per_s"], r["mib_per_1k_particles"], r["split"]))
    for part in dict.fromkeys(r["part"] for r in rows):
        for threads in (1, 2):
            sel = [r for r in rows if r["part"] == part and r["threads"] == threads]
            if len(sel) == 2:
                a, b = sel
                print("%s, %d thread(s): N -> %.1fN particles, time per step x%.2f" % (
                    part, threads, b["particles"] / a["particles"], b["s_per_step"] / a["s_per_step"]))
    path = os.path.join(ROOT, "bench", "results", "performance.csv")
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    print("wrote", path)


if __name__ == "__main__":
    main()
