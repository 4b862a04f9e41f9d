#!/usr/bin/python3
"""What accuracy costs in time: sweeps of the numerical knobs on cases with a known answer.

Each run is a real `cosim` run of a scene in configs/ with one knob changed (the scene is
written next to its run folder). For every run the error against the reference, the wall time,
the simulated time and the peak resident memory of the largest process are recorded in one CSV
(cost_s: wall seconds of the time stepping, the sum of metrics.csv's wall_step, so start-up is
left out; wall_s: the whole run)
(bench/results/accuracy_cost.csv); `scripts/plot pareto` draws error against wall time with the
Pareto front of each case, and docs/accuracy-cost.md reads the table.

Cases and their references:
  hydrostatic      RMS interior pressure error / (rho g H), 1.5-2 s    analytic rho g h
  dam_break        mean |x_front / x_MM - 1| at T = 1.22, 2.00, 2.55   Martin & Moyce (1952), its clock
                   moved by the release offset 0.175 (docs/validation.md)
  settling         |v_terminal / v_SN - 1| (3D, Re about 100)           Schiller-Naumann sphere
  restitution      |e_measured / e - 1| (bead on a wall, e = 0.5)       the scene's e
  packed_bed       |grad p_interior / Ergun - 1| (kinematic bed, 2D)    Ergun (1952)
  glass_bead       RMS gap of water and bead fronts to the finest run   self-convergence
  porous_dam_break worst RMS free-surface error of the five profiles (m) Liu et al. (1999)
Knobs: particle spacing, dt and CFL number, PPE solver and tolerance, kernel and h/dx, drag
law, coupling scheme and width, DEM steps per contact and integrator, the start's relaxation.

  bench/accuracy_cost/run.py --quick        about 6 minutes on 2 cores (full: about 19)
  bench/accuracy_cost/run.py                the full sweep (docs/accuracy-cost.md: run time)
  bench/accuracy_cost/run.py --cases dam_break,settling
"""
import argparse
import copy
import csv
import os
import subprocess
import sys
import time

import numpy as np
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
import peak_memory  # noqa: E402
import run_frames  # noqa: E402
from references import (dam_break_error, hydrostatic_error, packed_bed_error,  # noqa: E402
                        porous_dam_break_error, restitution_error, settling_error)

# COSIM_BIN: the folder of the executables (the tests point it at their build).
COSIM = os.path.join(os.environ.get("COSIM_BIN", os.path.join(ROOT, "build", "bin")), "cosim")


def set_key(tree, dotted, value):
    """Sets tree[a][b][c] for 'a.b.c', creating the sections that are missing."""
    keys = dotted.split(".")
    node = tree
    for k in keys[:-1]:
        node = node.setdefault(k, {})
    node[keys[-1]] = value


REUSE = False  # --reuse: keep a finished run whose scene is unchanged


class RunFailed(Exception):
    """A run that stopped (a blow-up, a refused setting): recorded as failed, not an error of
    the sweep. The message is the first error line of its log."""

    def __init__(self, folder):
        lines = [l for l in open(folder + ".log") if "[error]" in l]
        super().__init__(lines[0].split("[error] ", 1)[-1].strip() if lines else "see " + folder + ".log")


def run_scene(base, overrides, folder):
    """Runs cosim on `base` with `overrides`; returns (wall s, stepping s, peak RSS MiB, steps,
    scene)."""
    with open(os.path.join(ROOT, base)) as f:
        scene = yaml.safe_load(f)
    scene = copy.deepcopy(scene)
    scene.setdefault("output", {})["progress"] = "off"
    scene.pop("checkpoint", None)
    for k, v in overrides.items():
        set_key(scene, k, v)
    os.makedirs(os.path.dirname(folder), exist_ok=True)
    scene_path = folder + ".yaml"
    text = yaml.safe_dump(scene, sort_keys=False)
    cost_path, failed_path = folder + ".cost", folder + ".failed"
    if REUSE and os.path.exists(scene_path) and open(scene_path).read() == text:
        if os.path.exists(cost_path):
            wall, rss = (float(v) for v in open(cost_path).read().split())
            return finish(folder, wall, rss, scene)
        if os.path.exists(failed_path):  # a run that stopped is a result too
            raise RunFailed(folder)
    for stale in (cost_path, failed_path):
        if os.path.exists(stale):
            os.remove(stale)
    with open(scene_path, "w") as f:
        f.write(text)
    # The peak of the largest of cosim and its partners, without this process's own size.
    with open(folder + ".log", "w") as log:
        status, wall, rss, _ = peak_memory.run([COSIM, scene_path, "--output", folder,
                                                "--overwrite"], stdout=log,
                                               stderr=subprocess.STDOUT)
    if status != 0:
        open(failed_path, "w").close()
        raise RunFailed(folder)
    with open(cost_path, "w") as f:
        f.write("%r %r\n" % (wall, rss))
    return finish(folder, wall, rss, scene)


def finish(folder, wall, rss, scene):
    metrics = np.atleast_1d(np.genfromtxt(os.path.join(folder, "metrics.csv"), delimiter=",", names=True))
    stepping = float(np.sum(metrics["wall_step"]))
    return wall, stepping, rss, len(metrics), scene


def front_series(run, scene):
    d = scene["solid"]["fill"][0]["diameter"]
    return np.array(run_frames.coupled_fronts(run, scene["fluid"]["particle_spacing"], d))


# --- the sweeps -------------------------------------------------------------------------------

def sweeps(quick):
    """case -> (base scene, error function, error name, [(knob, value, overrides)])."""
    hs = "configs/validation/isph_hydrostatic.yaml"
    db = "configs/validation/isph_dam_break.yaml"
    st = "configs/validation/coupled_settling_sphere.yaml"
    ri = "configs/validation/dem_wall_impact.yaml"
    gb = "configs/glass_bead_dam_break.yaml"
    pb = "configs/validation/coupled_packed_bed.yaml"
    pd = "configs/validation/isph_porous_dam_break.yaml"
    pick = (lambda q, f: q) if quick else (lambda q, f: f)
    out = {}
    out["hydrostatic"] = (hs, hydrostatic_error, "RMS pressure error / rho g H (1.5-2 s)", [
        *[("particle_spacing", dx, {"fluid.particle_spacing": dx})
          for dx in pick([0.01, 0.005, 0.0025], [0.01, 0.005, 0.0025, 0.00125])],
        *[("dt", dt, {"time.dt": dt}) for dt in pick([4e-3, 1e-3], [8e-3, 4e-3, 1e-3, 5e-4])],
        *[("ppe_tolerance", tol, {"fluid.ppe.tolerance": tol}) for tol in pick([1e-4], [1e-3, 1e-4, 1e-6])],
        *[("ppe_solver", s, {"fluid.ppe.solver": s}) for s in pick(["cg_amg"], ["cg_amg", "cholmod"])],
        *[("smoothing_ratio", r, {"fluid.smoothing_ratio": r}) for r in pick([1.6], [1.6, 2.0])],
    ])
    out["dam_break"] = (db, dam_break_error, "mean |x_front/x_MM - 1|, MM time - 0.175", [
        *[("particle_spacing", dx, {"fluid.particle_spacing": dx})
          for dx in pick([0.01, 0.005, 0.0025], [0.01, 0.005, 0.0025, 0.00125])],
        *[("cfl", c, {"fluid.cfl": c}) for c in pick([0.1], [0.1, 0.5])],
        *[("dt", dt, {"time.dt": dt}) for dt in pick([5e-4], [2e-3, 5e-4, 2.5e-4])],
        *[("kernel", k, {"fluid.kernel": k}) for k in pick(["quintic_spline"], ["cubic_spline", "quintic_spline"])],
        *[("smoothing_ratio", r, {"fluid.smoothing_ratio": r}) for r in pick([1.6], [1.6, 2.0])],
        *[("ppe_tolerance", tol, {"fluid.ppe.tolerance": tol}) for tol in pick([1e-4], [1e-3, 1e-4, 1e-6])],
        # Per-step shifting, alone and with the larger step it allows at 50k particles
        # (docs/performance.md).
        *[("shifting_cfl", "%g_%g" % sc, {"fluid.shifting": sc[0], "fluid.cfl": sc[1]})
          for sc in pick([], [(0.5, 0.25), (0.5, 0.4)])],
        # The sub-particle-scale eddy viscosity at the usual constant, alone and with the
        # shifting at CFL 0.4 (at 50k particles the nearest our front comes to the experiment).
        *[("smagorinsky", name, keys) for name, keys in pick([], [
            ("0.12", {"fluid.smagorinsky": 0.12}),
            ("0.12_shifting_0.5_cfl_0.4",
             {"fluid.smagorinsky": 0.12, "fluid.shifting": 0.5, "fluid.cfl": 0.4})])],
    ])
    out["settling"] = (st, settling_error, "|v_terminal/v_SN - 1|", [
        *[("particle_spacing", dx, {"fluid.particle_spacing": dx})
          for dx in pick([0.0027, 0.005], [0.0027, 0.003333333, 0.005])],
        *[("drag", law, {"fluid.interaction.drag": law}) for law in pick(["akbari"], ["akbari", "blended"])],
        *[("scheme", s, {"coupling.scheme": s}) for s in ["parallel"]],
        *[("dt", dt, {"time.dt": dt}) for dt in pick([1e-3], [4e-3, 1e-3, 5e-4])],
        *[("coupling_width", c, {"fluid.interaction.coupling_width": c}) for c in pick([1], [1, 1.5, 3])],
    ])
    # One coupling step over the whole contact, so the DEM's own step (t_c / N) sets the error.
    one_step = {"time.dt": 2e-3, "output.frame_interval": 0}
    out["restitution"] = (ri, restitution_error, "|e/e_set - 1|", [
        *[("steps_per_contact", n, {**one_step, "solid.steps_per_contact": n})
          for n in pick([5, 10, 20, 50, 100], [3, 5, 10, 20, 50, 100, 200])],
        *[("integrator", "symplectic_euler_N%d" % n, {**one_step, "solid.integrator": "symplectic_euler",
                                              "solid.steps_per_contact": n})
          for n in pick([10, 50], [5, 10, 20, 50, 100])],
    ])
    # A frame every 0.5 ms (about 7 coupling steps): the gradient's noise between frames
    # averages out.
    frames = {"output.frame_interval": 5e-4}
    out["packed_bed"] = (pb, packed_bed_error, "|grad p / Ergun - 1| inside the bed", [
        *[("particle_spacing", dx, {**frames, "fluid.particle_spacing": dx})
          for dx in pick([0.0018], [0.00216, 0.0018])],
        *[("drag", law, {**frames, "fluid.interaction.drag": law})
          for law in pick(["blended"], ["blended", "akbari"])],
        *[("initial_relaxation_tolerance", tol,
           {**frames, "fluid.interaction.initial_relaxation_tolerance": tol})
          for tol in pick([0.05], [0.05, 0.002])],
        *[("scheme", s, {**frames, "coupling.scheme": s}) for s in ["parallel"]],
        *[("ppe_tolerance", tol, {**frames, "fluid.ppe.tolerance": tol})
          for tol in pick([1e-4], [1e-4, 1e-6])],
        *[("smoothing_ratio", r, {**frames, "fluid.smoothing_ratio": r}) for r in pick([], [1.6])],
    ])
    # The scene's frames (every 0.05 s) hold the five measured times.
    out["porous_dam_break"] = (pd, porous_dam_break_error, "worst RMS profile error (m)", [
        *[("particle_spacing", dx, {"fluid.particle_spacing": dx}) for dx in pick([], [0.005])],
        *[("dt", dt, {"time.dt": dt}) for dt in pick([2e-3], [2e-3, 5e-4])],
        *[("resistance_form", f, {"fluid.resistance.form": f})
          for f in pick(["eq6"], ["eq6", "varans"])],
        *[("adaptive_smoothing", a, {"fluid.adaptive_smoothing": a}) for a in pick([], [False])],
        # The scene has Jensen et al. (2014)'s constants; Akbari's are the solver's defaults.
        *[("resistance_constants", c, {"fluid.resistance.alpha_c": 200.0,
                                       "fluid.resistance.beta_c": 1.1})
          for c in pick([], ["akbari_200_1.1"])],
    ])
    out["glass_bead"] = (gb, None, "RMS front gap to the finest run / column width", [
        # Coarser than 3 mm the 9 mm gate is thinner than its three particle layers. The
        # coupling kernel keeps its width in metres (that of the 3 mm run, 1.3 x 3 mm) as the
        # fluid is refined: unresolved coupling averages over a few beads, and with the fluid's
        # own kernel the finer runs resolve single beads and converge to other physics
        # (docs/accuracy-cost.md).
        *[("particle_spacing", dx, {"fluid.particle_spacing": dx,
                                    "fluid.interaction.coupling_width": round(0.003 / dx, 6)})
          for dx in pick([0.003, 0.002], [0.003, 0.002, 0.0015])],
        *[("particle_spacing_own_kernel", dx, {"fluid.particle_spacing": dx})
          for dx in pick([], [0.0015])],
        *[("coupling_width", c, {"fluid.interaction.coupling_width": c}) for c in pick([], [2])],
        # The DEM's substeps per coupling step (t_c / N; not an order knob here: the reference
        # is the finest fluid, so these measure how far the substeps move the fronts).
        *[("dem_steps_per_contact", n, {"solid.steps_per_contact": n}) for n in pick([], [10, 40])],
        *[("scheme", "parallel", {"coupling.scheme": "parallel"})],
        *[("drag", "ergun_wen_yu", {"fluid.interaction.drag": "ergun_wen_yu"})],
    ])
    return out


# Settings every run of a case shares with its base run.
plan_base_overrides = {"restitution": {"time.dt": 2e-3, "output.frame_interval": 0},
                       "packed_bed": {"output.frame_interval": 5e-4}}


def glass_bead_errors(results):
    """Self-convergence: every run against the finest serial run of the same settings."""
    finest = min((r for r in results if r["knob"] == "particle_spacing"),
                 key=lambda r: float(r["value"]))
    ref = finest["fronts"]
    width = 0.06
    for r in results:
        f = r["fronts"]
        n = min(len(f), len(ref))
        gap = np.concatenate([f[:n, 1] - ref[:n, 1], f[:n, 2] - ref[:n, 2]])
        r["error"] = float(np.sqrt(np.mean(gap**2)) / width)
        r["reference"] = "dx = %g m" % float(finest["value"])
    finest["is_reference"] = True
    finest["reference"] = "this run"


# Error a user might aim for on each case: the table lists the cheapest run reaching each.
TARGETS = {"hydrostatic": [0.02, 0.01, 0.005], "dam_break": [0.15, 0.10, 0.05],
           "settling": [0.10, 0.05, 0.02], "restitution": [0.01, 0.001],
           "packed_bed": [0.10, 0.05, 0.02],
           "glass_bead": [0.10, 0.05, 0.02],
           "porous_dam_break": [0.03, 0.02]}  # m, the validation bound 0.02
# Knob -> (scene key, the step size it sets), for the observed order error ~ size^p.
ORDER_KNOBS = {"particle_spacing": ("fluid.particle_spacing", lambda v: float(v)),
               "dt": ("time.dt", lambda v: float(v)),
               "steps_per_contact": ("solid.steps_per_contact", lambda v: 1.0 / float(v))}
# A run whose error is above this has gone unstable, not inaccurate: it is kept in the CSV and
# the figure but left out of the order fits and the table.
UNSTABLE = 0.3


def get_key(tree, dotted, fallback=None):
    node = tree
    for k in dotted.split("."):
        if not isinstance(node, dict) or k not in node:
            return fallback
        node = node[k]
    return node


def usable(r):
    return r.get("status") == "ok" and 1e-12 < r["error"] < UNSTABLE and not r.get("is_reference")


def observed_orders(rows):
    """(case, knob, order, runs) from a least-squares fit of log error on log step size, over
    the base run (its value read from its scene) and the runs of one knob."""
    out = []
    for case in dict.fromkeys(r["case"] for r in rows):
        base = [r for r in rows if r["case"] == case and r["knob"] == "base"]
        for knob, (key, size_of) in ORDER_KNOBS.items():
            sel = [r for r in rows if r["case"] == case and r["knob"] == knob and usable(r)]
            values = [size_of(r["value"]) for r in sel]
            for r in base:
                v = r["scene_values"].get(key)
                if v is not None and usable(r) and all(abs(size_of(v) - x) > 1e-12 for x in values):
                    sel.append(r)
                    values.append(size_of(v))
            if len(sel) < 2:
                continue
            x = np.log(values)
            y = np.log([r["error"] for r in sel])
            out.append((case, knob, float(np.polyfit(x, y, 1)[0]), len(sel)))
    return out


def summary_markdown(rows, orders):
    lines = ["| case | target error | cheapest run reaching it | error | stepping s | stepping s per simulated s |",
             "|---|---|---|---|---|---|"]
    for case, targets in TARGETS.items():
        sel = [r for r in rows if r["case"] == case]
        if not sel:
            continue
        for target in targets:
            ok = [r for r in sel if r["error"] <= target and usable(r)]
            if ok:
                best = min(ok, key=lambda r: r["cost_s"])
                lines.append("| %s | %g | %s = %s | %.3g | %.3g | %.3g |" % (
                    case, target, best["knob"], best["value"], best["error"], best["cost_s"],
                    best["cost_per_sim_s"]))
            elif any(usable(r) for r in sel):
                lines.append("| %s | %g | none of the runs | best %.3g | | |" % (
                    case, target, min(r["error"] for r in sel if usable(r))))
    lines += ["", "| case | knob | observed order | runs |", "|---|---|---|---|"]
    lines += ["| %s | %s | %.2f | %d |" % o for o in orders]
    failed = [r for r in rows if r.get("status", "ok") != "ok"]
    if failed:
        lines += ["", "| case | setting | failed |", "|---|---|---|"]
        lines += ["| %s | %s = %s | %s |" % (r["case"], r["knob"], r["value"], r["status"][8:].replace("|", "/"))
                  for r in failed]
    return "\n".join(lines) + "\n"


def main():
    parser = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("--quick", action="store_true", help="the short sweep (about 5 minutes)")
    parser.add_argument("--cases", default="", help="comma-separated subset of the cases")
    parser.add_argument("--out", default=os.path.join(ROOT, "bench", "results", "accuracy_cost"))
    parser.add_argument("--reuse", action="store_true",
                        help="keep the finished runs whose scene is unchanged (their timings too)")
    args = parser.parse_args()
    global REUSE
    REUSE = args.reuse
    if not os.path.exists(COSIM):
        sys.exit("accuracy_cost: %s is missing: build first (scripts/build)" % COSIM)
    plan = sweeps(args.quick)
    chosen = [c for c in args.cases.split(",") if c] or list(plan)
    unknown = [c for c in chosen if c not in plan]
    if unknown:
        sys.exit("accuracy_cost: unknown case(s) %s; cases are %s" % (", ".join(unknown), ", ".join(plan)))
    threads = os.environ.get("OMP_NUM_THREADS", str(os.cpu_count()))
    started = time.monotonic()
    rows = []
    for case in chosen:
        base, error_of, error_name, variants = plan[case]
        results = [("base", "scene", plan_base_overrides.get(case, {}))] + variants
        case_rows = []
        for knob, value, overrides in results:
            folder = os.path.join(args.out, case, "%s_%s" % (knob, value))
            try:
                wall, stepping, rss, steps, scene = run_scene(base, overrides, folder)
            except RunFailed as failure:
                print("%-12s %-18s %-16s FAILED: %s" % (case, knob, value, str(failure)[:160]), flush=True)
                rows.append(dict(case=case, knob=knob, value=value, error=float("nan"),
                                 error_name=error_name, status="failed: " + str(failure),
                                 scene=os.path.relpath(folder + ".yaml", ROOT)))
                continue
            row = dict(status="ok", case=case, knob=knob, value=value, wall_s=wall, cost_s=stepping,
                       peak_rss_mib=rss, steps=steps, sim_s=scene["time"]["end"],
                       cost_per_sim_s=stepping / scene["time"]["end"],
                       threads=threads, error_name=error_name, reference="",
                       scene=os.path.relpath(folder + ".yaml", ROOT),
                       scene_values={k: get_key(scene, k) for k, _ in ORDER_KNOBS.values()})
            if error_of is not None:
                row["error"] = error_of(folder, scene)
            else:
                row["fronts"] = front_series(folder, scene)
            case_rows.append(row)
            if error_of is not None:
                print("%-12s %-18s %-16s error %.4g  stepping %.3g s (total %.1f s)  peak %.0f MiB" % (
                    case, knob, value, row["error"], stepping, wall, rss), flush=True)
        if error_of is None:
            glass_bead_errors(case_rows)
            for row in case_rows:
                row.pop("fronts")
                print("%-12s %-18s %-16s error %.4g  stepping %.3g s (total %.1f s)  peak %.0f MiB" % (
                    case, row["knob"], row["value"], row["error"], row["cost_s"], row["wall_s"],
                    row["peak_rss_mib"]))
        rows += case_rows
    path = os.path.join(os.path.dirname(args.out), "accuracy_cost.csv")
    fields = ["case", "knob", "value", "status", "error", "error_name", "reference", "cost_s",
              "wall_s", "sim_s", "cost_per_sim_s", "steps", "peak_rss_mib", "threads", "scene"]
    with open(path, "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=fields)
        w.writeheader()
        for r in rows:
            w.writerow({k: r.get(k, "") for k in fields})
    orders = observed_orders(rows)
    for case, knob, order, n in orders:
        print("%-12s observed order in %-18s %.2f (%d runs)" % (case, knob, order, n))
    table = os.path.join(os.path.dirname(args.out), "accuracy_cost.md")
    with open(table, "w") as f:
        f.write(summary_markdown(rows, orders))
    print("wrote %s and %s (%d runs in %.0f s)" % (path, table, len(rows), time.monotonic() - started))


if __name__ == "__main__":
    main()
