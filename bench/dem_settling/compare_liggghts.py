#!/usr/bin/env python3
"""Our DEM against LIGGGHTS on the settled bed, side by side: prints a table and writes CSV.

Both codes settle the same lattice of 2.7 mm beads (gen_dem.py / dem_settling) for 10,000
untimed steps and time the next 2,000 (LIGGGHTS's last "Loop time"). This machine's speed
drifts by 20-30 % within minutes, so the runs go in pairs, back to back, and every other pair
starts with LIGGGHTS: read the ratios pair by pair, not the best of each column.

  compare_liggghts.py [--sizes 10k 50k] [--threads 1 2] [--pairs 3] [--csv FILE]

Without `liggghts` (Debian: apt-get install liggghts) it says so and exits 0; two ranks also
need `mpirun` (openmpi-bin).
"""
import argparse
import csv
import os
import re
import shutil
import statistics
import subprocess
import sys
import tempfile

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(HERE))
LATTICES = {"10k": (25, 25, 16), "50k": (50, 50, 20)}  # beads along x, y, z
SETTLE, STEPS = 10000, 2000


def beads_of(size):
    nx, ny, nz = LATTICES[size]
    return nx * ny * nz


def ours(build, lattice, threads, work):
    out = os.path.join(work, "ours.csv")
    if os.path.exists(out):
        os.remove(out)
    nx, ny, nz = lattice
    subprocess.run([os.path.join(build, "bin", "dem_settling"), "--dim", "3", "--nx", str(nx),
                    "--ny", str(ny), "--nz", str(nz), "--threads", str(threads), "--settle",
                    str(SETTLE), "--steps", str(STEPS), "--csv", out],
                   check=True, stdout=subprocess.DEVNULL)
    with open(out) as f:
        return float(next(csv.DictReader(f))["particle_steps_per_s"])


def liggghts(data, beads, ranks, work):
    command = ["liggghts", "-in", os.path.join(HERE, "in.liggghts_dem"), "-var", "data", data,
               "-var", "nsettle", str(SETTLE), "-var", "nsteps", str(STEPS), "-log", "none"]
    if ranks > 1:
        command = ["mpirun", "-np", str(ranks), "--bind-to", "core"] + command
    env = dict(os.environ, OMP_NUM_THREADS="1", OMPI_ALLOW_RUN_AS_ROOT="1",
               OMPI_ALLOW_RUN_AS_ROOT_CONFIRM="1")
    run = subprocess.run(command, cwd=work, env=env, capture_output=True, text=True)
    loops = re.findall(r"^Loop time of ([0-9.eE+-]+)", run.stdout, re.MULTILINE)
    if run.returncode != 0 or len(loops) < 2:
        sys.exit("compare_liggghts: LIGGGHTS failed (%s):\n%s" %
                 (" ".join(command), (run.stdout + run.stderr)[-2000:]))
    return beads * STEPS / float(loops[-1])


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--sizes", nargs="+", default=["10k", "50k"], choices=sorted(LATTICES))
    parser.add_argument("--threads", nargs="+", type=int, default=[1, 2])
    parser.add_argument("--pairs", type=int, default=3)
    parser.add_argument("--build", default=os.path.join(ROOT, "build"))
    parser.add_argument("--csv", default=os.path.join(ROOT, "bench", "results",
                                                      "dem_vs_liggghts.csv"))
    args = parser.parse_args()
    if shutil.which("liggghts") is None:
        print("liggghts is not installed (apt-get install liggghts): no side-by-side figure")
        return 0
    if any(t > 1 for t in args.threads) and shutil.which("mpirun") is None:
        print("mpirun is not installed (apt-get install openmpi-bin): one rank only")
        args.threads = [t for t in args.threads if t == 1]
    os.makedirs(os.path.dirname(os.path.abspath(args.csv)), exist_ok=True)
    rows = []
    with tempfile.TemporaryDirectory() as work:
        for size in args.sizes:
            lattice = LATTICES[size]
            beads = beads_of(size)
            subprocess.run([sys.executable, os.path.join(HERE, "gen_dem.py")] +
                           [str(n) for n in lattice] + ["12345", os.path.join(work, size)],
                           check=True, stdout=subprocess.DEVNULL)
            data = os.path.join(work, size + ".data")
            for threads in args.threads:
                for pair in range(args.pairs):
                    first = "liggghts" if pair % 2 else "ours"
                    if first == "ours":
                        a = ours(args.build, lattice, threads, work)
                        b = liggghts(data, beads, threads, work)
                    else:
                        b = liggghts(data, beads, threads, work)
                        a = ours(args.build, lattice, threads, work)
                    rows.append({"beads": beads, "threads": threads, "pair": pair + 1,
                                 "first": first, "ours_particle_steps_per_s": a,
                                 "liggghts_particle_steps_per_s": b, "ratio": a / b})
                    print("%6d beads, %d thread(s)/rank(s), pair %d (%s first): ours %.2f M, "
                          "LIGGGHTS %.2f M particle-steps/s, ratio %.2f" %
                          (beads, threads, pair + 1, first, a / 1e6, b / 1e6, a / b), flush=True)
    with open(args.csv, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    print("\nbeads  threads  ours ahead  median ratio")
    for size in args.sizes:
        beads = beads_of(size)
        for threads in args.threads:
            ratios = [r["ratio"] for r in rows if r["beads"] == beads and r["threads"] == threads]
            print("%6d  %7d  %4d of %d  %12.2f" % (beads, threads, sum(x >= 1 for x in ratios),
                                                   len(ratios), statistics.median(ratios)))
    print("results: " + args.csv)
    return 0


if __name__ == "__main__":
    sys.exit(main())
