#!/usr/bin/python3
"""A weakly compressible SPH code on the same dam break, for issue 7's side-by-side figure.

Runs the dam break example of PySPH (Debian package python3-pysph, its WCSPH scheme: Tait
equation of state with c0 = 10 sqrt(2 g 2a), continuity equation, artificial viscosity 0.1,
XSPH, Wendland quintic kernel with h = 1.3 dx, predictor-corrector) on its a x 2a column
(a = 1 m there) at the spacing of bench/fluid_dam_break_50k/run.sh, dx = a/160: about 51,700
fluid particles. It takes STEPS steps (default 40) at the example's own fixed step 0.125 h / c0
(its adaptive step falls to 2e-9 s within 600 steps in this version, measured at a/80), times
them, and prints in the units of run.sh:

  - wall seconds per step and particle-steps per second (fluid particles, as run.sh counts);
  - wall seconds per simulated second at the a = 0.1 m of our scene, with the steps that a
    WCSPH code takes there: issue 7's 50,000 per simulated second, and the example's own step
    (0.125 h / c0 scales with sqrt(a), so its steps per t sqrt(2g/a) do not depend on a);
  - the same for our ISPH from the last row of bench/results/fluid_dam_break_50k.csv, when
    there is one, and the ratio.

Appends a row to bench/results/fluid_wcsph_pysph.csv. THREADS (default 2), STEPS, DIVISIONS
(a/dx, default 160). Without python3-pysph it says so and exits 0, as the DEM benchmark does
without liggghts.
"""
import csv
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = os.path.join(ROOT, "bench", "results")
EXAMPLE = "/usr/lib/python3/dist-packages/pysph/examples/dam_break_2d.py"
ISSUE_WCSPH_STEPS_PER_S = 50000.0  # issue 7: a WCSPH code at this resolution, a = 0.1 m
OUR_A = 0.1  # m, the column width of configs/validation/isph_dam_break.yaml
G = 9.81


def main():
    if not os.path.exists(EXAMPLE):
        print("python3-pysph is not installed (apt-get install python3-pysph): no side-by-side "
              "WCSPH figure")
        return 0
    threads = os.environ.get("THREADS", "2")
    steps = int(os.environ.get("STEPS", "40"))
    divisions = int(os.environ.get("DIVISIONS", "160"))
    a = 1.0  # m, PySPH's example
    dx = a / divisions
    h = 1.3 * dx
    c0 = 10.0 * math.sqrt(2.0 * G * 2.0 * a)
    dt = 0.125 * h / c0
    out = os.path.join(RESULTS, "fluid_wcsph_pysph", "a%d_t%s" % (divisions, threads))
    os.makedirs(out, exist_ok=True)
    command = [sys.executable, EXAMPLE, "--dx", repr(dx), "--openmp", "--no-adaptive-timestep",
               "--timestep", repr(dt), "--max-steps", str(steps), "--disable-output", "-d", out]
    env = dict(os.environ, OMP_NUM_THREADS=threads)
    with open(os.path.join(out, "run.log"), "w") as log:
        subprocess.run(command, check=True, stdout=log, stderr=subprocess.STDOUT, env=env)
    # PySPH's profile: time per function over the run; the first acceleration (before step 1)
    # is left out, as run.sh leaves out the start.
    with open(os.path.join(out, "profile_info.csv")) as f:
        wall = sum(float(r["time"]) for r in csv.DictReader(f)
                   if r["level"] == "0" and r["function"] != "Integrator.initial_acceleration")
    fluid = boundary = None
    with open(os.path.join(out, "run.log")) as f:
        for line in f:
            if line.strip().startswith("fluid:"):
                fluid = int(line.split(":")[1])
            elif line.strip().startswith("boundary:"):
                boundary = int(line.split(":")[1])
    per_step = wall / steps
    own_steps_per_t = 1.0 / (dt * math.sqrt(2.0 * G / a))  # steps per unit of t sqrt(2g/a)
    own_steps_per_s = own_steps_per_t * math.sqrt(2.0 * G / OUR_A)
    row = {
        "code": "PySPH WCSPH (python3-pysph)", "divisions": divisions, "threads": threads,
        "fluid_particles": fluid, "boundary_particles": boundary, "steps": steps,
        "wall_s_per_step": round(per_step, 4),
        "particle_steps_per_s": round(fluid * steps / wall),
        "own_steps_per_simulated_s": round(own_steps_per_s),
        "wall_s_per_simulated_s_own_dt": round(own_steps_per_s * per_step),
        "wall_s_per_simulated_s_50k_steps": round(ISSUE_WCSPH_STEPS_PER_S * per_step),
    }
    print("PySPH WCSPH dam break, dx = a/%d: %d fluid + %d boundary particles, %s threads: %.3f "
          "wall s per step, %.3g particle-steps/s" %
          (divisions, fluid, boundary, threads, per_step, row["particle_steps_per_s"]))
    print("  at a = %g m: its own step (0.125 h / c0) is %.0f steps and %.0f wall s per simulated "
          "s; at issue 7's 50,000 steps per simulated s, %.0f wall s" %
          (OUR_A, own_steps_per_s, row["wall_s_per_simulated_s_own_dt"],
           row["wall_s_per_simulated_s_50k_steps"]))
    ours = os.path.join(RESULTS, "fluid_dam_break_50k.csv")
    if os.path.exists(ours):
        with open(ours) as f:
            rows = list(csv.DictReader(f))
        if rows:
            last = rows[-1]
            isph = float(last["wall_s_per_simulated_s"])
            row["isph_wall_s_per_simulated_s"] = isph
            row["isph_over_wcsph_50k_steps"] = round(isph / row["wall_s_per_simulated_s_50k_steps"], 3)
            print("  our ISPH (last row of %s: dx %s m, %s threads): %.0f wall s per simulated s, "
                  "%.3f of the WCSPH's at 50,000 steps (issue 7 asks at most 1/3)" %
                  (os.path.relpath(ours, ROOT), last["dx_m"], last["threads"], isph,
                   row["isph_over_wcsph_50k_steps"]))
    path = os.path.join(RESULTS, "fluid_wcsph_pysph.csv")
    old = []
    if os.path.exists(path):
        with open(path) as f:
            old = list(csv.DictReader(f))
    fields = list(row) + [k for r in old for k in r if k not in row]
    with open(path, "w") as f:
        w = csv.DictWriter(f, fieldnames=list(dict.fromkeys(fields)), restval="")
        w.writeheader()
        w.writerows(old + [row])
    return 0


if __name__ == "__main__":
    sys.exit(main())
