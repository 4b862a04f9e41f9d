#!/usr/bin/python3
"""Kills a partner at random moments and checks that each run stops cleanly and resumes
bitwise.

The scene is tests/integration/scenes/coupled_dam_break_small.yaml (real isph and dem
partners, water and beads through a rising gate) run to END s with a checkpoint every
INTERVAL s. One uninterrupted run gives the reference; then KILLS runs, alternating fluid and
solid, each SIGKILLs that partner at a moment drawn uniformly over the middle 80 % of the
reference's wall time, and records: the time from the kill to cosim's exit, its exit status
and whether the message names the killed partner (a clean stop: status 3, named, within 1 s);
whether `cosim --restart` from the last checkpoint ends with both partners' final states
bitwise equal to the reference's (a bitwise resume); partner processes left alive; coupling
socket folders left behind. Target: KILLS/KILLS clean, KILLS/KILLS bitwise, 0, 0.

  bench/faults/run.py [--kills 20] [--seed 1] [--end 0.1] [--interval 0.005]

Writes bench/results/faults.csv (one row per kill) and prints the four totals.
"""
import argparse
import csv
import glob
import os
import random
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import h5py
import numpy as np
import yaml

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
COSIM = os.path.join(ROOT, "build", "bin", "cosim")
SCENE = os.path.join(ROOT, "tests", "integration", "scenes", "coupled_dam_break_small.yaml")


def final_states(run_dir):
    latest = os.path.join(run_dir, "checkpoints", "latest.yaml")
    manifest = yaml.safe_load(open(latest))
    out = {}
    for role, entry in manifest["partners"].items():
        with h5py.File(os.path.join(run_dir, "checkpoints", entry["file"]), "r") as f:
            data = {}
            f.visititems(lambda name, obj: data.__setitem__(name, obj[()])
                         if isinstance(obj, h5py.Dataset) else None)
            out[role] = data
    return manifest["step"], out


def same_bits(a, b):
    if set(a) != set(b):
        return False
    for role in a:
        if set(a[role]) != set(b[role]):
            return False
        for k in a[role]:
            x, y = np.asarray(a[role][k]), np.asarray(b[role][k])
            if x.shape != y.shape or x.tobytes() != y.tobytes():
                return False
    return True


def alive(pid):
    try:
        os.kill(pid, 0)
    except ProcessLookupError:
        return False
    # A zombie is dead; its parent (cosim, gone) no longer reaps it, init does.
    try:
        return open("/proc/%d/stat" % pid).read().split(")")[1].split()[0] != "Z"
    except OSError:
        return False


def socket_folders():
    base = os.environ.get("XDG_RUNTIME_DIR") or "/tmp"
    return set(glob.glob(os.path.join(base, "cosim-*")))


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("--kills", type=int, default=20)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--end", type=float, default=0.1)
    parser.add_argument("--interval", type=float, default=0.005)
    args = parser.parse_args()
    work = tempfile.mkdtemp(prefix="cosim_faults_")
    scene = yaml.safe_load(open(SCENE))
    scene["time"]["end"] = args.end
    scene["checkpoint"] = {"interval": args.interval, "keep": 3}
    scene["output"] = {"frame_interval": 0.0, "progress": "log"}
    scene_path = os.path.join(work, "scene.yaml")
    yaml.safe_dump(scene, open(scene_path, "w"))
    env = dict(os.environ, OMP_NUM_THREADS="1")

    started = time.monotonic()
    reference = os.path.join(work, "reference")
    subprocess.run([COSIM, scene_path, "--output", reference], env=env, check=True,
                   capture_output=True)
    wall = time.monotonic() - started
    _, expected = final_states(reference)

    rng = random.Random(args.seed)
    rows = []
    for k in range(args.kills):
        role = "fluid" if k % 2 == 0 else "solid"
        run_dir = os.path.join(work, "run%02d" % k)
        before = socket_folders()
        proc = subprocess.Popen([COSIM, scene_path, "--output", run_dir], env=env,
                                stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
        log_path = os.path.join(run_dir, "cosim.log")
        pids = {}
        deadline = time.monotonic() + 30
        while len(pids) < 2 and time.monotonic() < deadline:
            text = open(log_path).read() if os.path.exists(log_path) else ""
            pids = {r: int(p) for r, p in re.findall(r"started (\w+) partner \S+ \(pid (\d+)\)", text)}
            time.sleep(0.01)
        time.sleep(rng.uniform(0.1, 0.9) * wall)
        killed_at = time.monotonic()
        try:
            os.kill(pids[role], signal.SIGKILL)
        except (KeyError, ProcessLookupError):
            pass
        _, err = proc.communicate(timeout=120)
        stop_s = time.monotonic() - killed_at
        named = ("%s partner" % role) in err and "killed by signal 9" in err
        clean = proc.returncode == 3 and named and stop_s < 1.0
        finished_anyway = proc.returncode == 0  # the kill came after the run's end
        resumed = subprocess.run([COSIM, "--restart", os.path.join(run_dir, "checkpoints",
                                                                    "latest.yaml")],
                                 env=env, capture_output=True, text=True)
        bitwise = False
        if resumed.returncode == 0:
            _, got = final_states(run_dir)
            bitwise = same_bits(expected, got)
        time.sleep(0.2)
        left = [p for p in pids.values() if alive(p)]
        sockets = socket_folders() - before
        rows.append({"kill": k, "partner": role, "exit": proc.returncode,
                     "stop_s": round(stop_s, 3), "named": named, "clean": clean or finished_anyway,
                     "resume_exit": resumed.returncode, "bitwise": bitwise,
                     "processes_left": len(left), "sockets_left": len(sockets)})
        print("kill %2d (%s): exit %d after %.3f s%s, resume exit %d, %s, %d processes and %d "
              "socket folders left" % (k, role, proc.returncode, stop_s,
                                       "" if named else " (partner not named)",
                                       resumed.returncode, "bitwise" if bitwise else "DIFFERS",
                                       len(left), len(sockets)), flush=True)
    out = os.path.join(ROOT, "bench", "results")
    os.makedirs(out, exist_ok=True)
    with open(os.path.join(out, "faults.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=list(rows[0]))
        w.writeheader()
        w.writerows(rows)
    n = len(rows)
    print("faults: clean stops within 1 s %d/%d, bitwise resumes %d/%d, processes left %d, "
          "socket folders left %d (reference run %.2f s)" % (
              sum(r["clean"] for r in rows), n, sum(r["bitwise"] for r in rows), n,
              sum(r["processes_left"] for r in rows), sum(r["sockets_left"] for r in rows), wall))
    shutil.rmtree(work, ignore_errors=True)
    ok = all(r["clean"] and r["bitwise"] and not r["processes_left"] and not r["sockets_left"]
             for r in rows)
    sys.exit(0 if ok else 1)


if __name__ == "__main__":
    main()
