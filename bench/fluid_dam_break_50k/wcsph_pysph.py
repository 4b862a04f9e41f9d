#!/usr/bin/python3
"""A weakly compressible SPH code on the same dam break, for the side-by-side figures of docs/performance.md.

Runs the WCSPH scheme of PySPH's dam-break example (Debian package python3-pysph: Tait equation
of state with c0 = 10 sqrt(2 g 2a), continuity equation, artificial viscosity 0.1, XSPH,
Wendland quintic kernel with h = 1.3 dx, predictor-corrector, a 4a x 4a tank of 4 dummy
layers) on a column of exactly a x 2a (a = 1 m; the flow is the same in T = t sqrt(2g/a) and
x/a) at the spacing of bench/fluid_dam_break_50k/run.sh, dx = a/160: 51,200 fluid particles,
at the example's own fixed step 0.125 h / c0 (its adaptive step falls to 2e-9 s within 600
steps in this version, measured at a/80).

The column is set here, not by the example: the example gives every particle the smoothing
length and mass of its default spacing (h = 1.3 x 0.03 m, m = 0.03^2 rho) whatever --dx says,
which at a/160 is a kernel 6 spacings wide and a step 15 times slower (0.586 s per step). Here h = 1.3 dx and m = dx^2 rho, particle centres from dx to a
and 2a with the wall midway between its first dummy row (x = 0) and the first fluid row, as
our scene has it.

Two modes:

  - default: STEPS steps (default 40) timed, and printed in the units of run.sh: wall seconds
    per step, particle-steps per second, wall seconds per simulated second at the a = 0.1 m of
    our scene with the yardstick's 50,000 steps per simulated second and with the example's own
    step (0.125 h / c0 scales with sqrt(a), so its steps per unit of T do not depend on a);
    the same for our ISPH from the last row of bench/results/fluid_dam_break_50k.csv and the
    ratio;
  - SURGE=1: the whole surge to T = 2.66 (run.sh's END = 0.19 s at a = 0.1 m), timed, and the
    front measured as run.sh and the validation test measure ours (the furthest fluid
    particle plus half a spacing, from the wall) against Martin & Moyce's a = 2.25 in series at
    T = 1.22 / 2.00 / 2.55, on the experiment's clock less its release offset
    (scripts/run_frames.py) and raw. At a/160 27 minutes on 2 threads (SISPH: 23).

SCHEME=sisph runs the example's incompressible scheme instead (SISPH, Muta, Ramachandran &
Negi 2020: an iterative pressure solve, step 0.125 h / sqrt(2 g 2a), ten times WCSPH's), an
ISPH beside ours. Appends a row to bench/results/fluid_wcsph_pysph.csv. THREADS (default 2),
DIVISIONS (a/dx, default 160). Without python3-pysph it says so and exits 0, as the DEM
benchmark does without liggghts.
"""
import csv
import glob
import math
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RESULTS = os.path.join(ROOT, "bench", "results")
EXAMPLES = "/usr/lib/python3/dist-packages/pysph/examples"
ISSUE_WCSPH_STEPS_PER_S = 50000.0  # the yardstick: a WCSPH code at this resolution, a = 0.1 m
OUR_A = 0.1  # m, the column width of configs/validation/isph_dam_break.yaml
A = 1.0  # m, the column width of PySPH's example
G = 9.81
RHO = 1000.0  # kg/m^3
SURGE_END_T = 2.66
SCHEMES = {"wcsph": "WCSPH", "sisph": "SISPH"}  # those of the example run here


def application():
    """PySPH's dam-break application with the column of our scene (run in a subprocess)."""
    sys.path.insert(0, EXAMPLES)
    import numpy as np
    from dam_break_2d import DamBreak2D
    from pysph.base.utils import get_particle_array
    from pysph.tools.geometry import get_2d_tank

    class ExactColumn(DamBreak2D):
        def create_particles(self):
            xt, yt = get_2d_tank(dx=self.dx, length=4.0 * A, height=4.0 * A,
                                 base_center=[2.0 * A, 0.0], num_layers=4)
            n = int(round(A / self.dx))
            xf, yf = np.mgrid[1:n + 1, 1:2 * n + 1] * self.dx
            m = self.dx**2 * RHO
            fluid = get_particle_array(name="fluid", x=xf.ravel(), y=yf.ravel(), h=self.h, m=m,
                                       rho=RHO)
            boundary = get_particle_array(name="boundary", x=xt, y=yt, h=self.h, m=m, rho=RHO)
            self.scheme.setup_properties([fluid, boundary])
            return [fluid, boundary]

    return ExactColumn()


def append_row(row):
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


def main():
    if not os.path.exists(os.path.join(EXAMPLES, "dam_break_2d.py")):
        print("python3-pysph is not installed (apt-get install python3-pysph): no side-by-side "
              "WCSPH figure")
        return 0
    threads = os.environ.get("THREADS", "2")
    divisions = int(os.environ.get("DIVISIONS", "160"))
    surge = os.environ.get("SURGE", "0") == "1"
    scheme = os.environ.get("SCHEME", "wcsph")
    if scheme not in SCHEMES:
        print("SCHEME=%s: not one of %s" % (scheme, ", ".join(SCHEMES)))
        return 2
    dx = A / divisions
    # The example's fixed steps: 0.125 h / c0, and for SISPH 0.125 h / sqrt(2 g 2a) (c0 / 10).
    c0 = 10.0 * math.sqrt(2.0 * G * 2.0 * A)
    dt = 0.125 * 1.3 * dx / (c0 if scheme == "wcsph" else c0 / 10.0)
    if surge:
        end = SURGE_END_T / math.sqrt(2.0 * G / A)
        steps = int(math.ceil(end / dt))
        limit = ["--tf", repr(end), "--pfreq", str(max(1, steps // 120))]
    else:
        steps = int(os.environ.get("STEPS", "40"))
        limit = ["--max-steps", str(steps), "--disable-output"]
    out = os.path.join(RESULTS, "fluid_wcsph_pysph",
                       "%s_a%d_t%s%s" % (scheme, divisions, threads, "_surge" if surge else ""))
    os.makedirs(out, exist_ok=True)
    for old in glob.glob(os.path.join(out, "*.hdf5")) + glob.glob(os.path.join(out, "*.npz")):
        os.remove(old)
    command = [sys.executable, os.path.abspath(__file__), "--app", "--scheme", scheme,
               "--dx", repr(dx), "--openmp",
               "--no-adaptive-timestep", "--timestep", repr(dt), "-d", out] + limit
    env = dict(os.environ, OMP_NUM_THREADS=threads)
    with open(os.path.join(out, "run.log"), "w") as log:
        subprocess.run(command, check=True, stdout=log, stderr=subprocess.STDOUT, env=env)
    # PySPH's profile: time per function over the run; the first acceleration (before step 1)
    # and the output are left out, as run.sh leaves out the start and times the steps.
    with open(os.path.join(out, "profile_info.csv")) as f:
        wall = sum(float(r["time"]) for r in csv.DictReader(f)
                   if r["level"] == "0" and r["function"] not in
                   ("Integrator.initial_acceleration", "Solver.dump_output"))
    with open(os.path.join(out, "run.log")) as f:
        counts = {k.strip(): v for k, _, v in (line.partition(":") for line in f)
                  if k.strip() in ("fluid", "boundary")}
    fluid, boundary = int(counts["fluid"]), int(counts["boundary"])
    per_step = wall / steps
    own_steps_per_s = 1.0 / (dt * math.sqrt(2.0 * G / A)) * math.sqrt(2.0 * G / OUR_A)
    row = {
        "code": "PySPH %s (python3-pysph)" % SCHEMES[scheme], "divisions": divisions,
        "threads": threads,
        "fluid_particles": fluid, "boundary_particles": boundary, "steps": steps,
        "wall_s_per_step": round(per_step, 4),
        "particle_steps_per_s": round(fluid * steps / wall),
        "own_steps_per_simulated_s": round(own_steps_per_s),
        "wall_s_per_simulated_s_own_dt": round(own_steps_per_s * per_step),
        "wall_s_per_simulated_s_50k_steps": round(ISSUE_WCSPH_STEPS_PER_S * per_step),
    }
    print("PySPH %s dam break, dx = a/%d: %d fluid + %d boundary particles, %s threads, %d "
          "steps: %.4f wall s per step, %.3g particle-steps/s" %
          (SCHEMES[scheme], divisions, fluid, boundary, threads, steps, per_step,
           row["particle_steps_per_s"]))
    print("  at a = %g m: its own step is %.0f steps and %.0f wall s per simulated s" %
          (OUR_A, own_steps_per_s, row["wall_s_per_simulated_s_own_dt"]) +
          ("; at the yardstick's 50,000 steps per simulated s, %.0f wall s" %
           row["wall_s_per_simulated_s_50k_steps"] if scheme == "wcsph" else ""))
    if surge:
        sys.path.insert(0, os.path.join(ROOT, "scripts"))
        import run_frames
        series, _ = run_frames.pysph_fronts(out)
        offset = run_frames.MARTIN_MOYCE_RELEASE_OFFSET
        corrected = run_frames.martin_moyce_errors(series, offset)
        raw = run_frames.martin_moyce_errors(series, 0.0)
        for T in corrected:
            row["front_error_T%.2f_pct" % T] = round(corrected[T], 1)
        row["front_error_mean_pct"] = round(sum(corrected.values()) / len(corrected), 1)
        for T in raw:
            row["raw_front_error_T%.2f_pct" % T] = round(raw[T], 1)
        print("  front against Martin & Moyce (its clock less the release offset %g): " % offset +
              ", ".join("T = %.2f %+.1f %% (raw %+.1f %%)" % (T, e, raw[T])
                        for T, e in corrected.items()) +
              "; mean %+.1f %%" % row["front_error_mean_pct"])
    ours = os.path.join(RESULTS, "fluid_dam_break_50k.csv")
    if scheme == "wcsph" and os.path.exists(ours):
        with open(ours) as f:
            rows = list(csv.DictReader(f))
        if rows:
            last = rows[-1]
            isph = float(last["wall_s_per_simulated_s"])
            row["isph_wall_s_per_simulated_s"] = isph
            row["isph_over_wcsph_50k_steps"] = round(isph / row["wall_s_per_simulated_s_50k_steps"], 3)
            print("  our ISPH (last row of %s: dx %s m, %s threads): %.0f wall s per simulated s, "
                  "%.3f of the WCSPH's at 50,000 steps (the target: at most 1/3)" %
                  (os.path.relpath(ours, ROOT), last["dx_m"], last["threads"], isph,
                   row["isph_over_wcsph_50k_steps"]))
    append_row(row)
    return 0


if __name__ == "__main__":
    if len(sys.argv) > 1 and sys.argv[1] == "--app":
        del sys.argv[1]
        application().run()
    else:
        sys.exit(main())
