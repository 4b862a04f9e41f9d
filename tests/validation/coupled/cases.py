"""validation.coupled.* cases that run the real processes (cosim + isph + dem) on a scene of
configs/ and check the outcome with a stated tolerance. Run by ctest with Debian's python3."""
import math
import os
import sys

import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.dirname(os.path.dirname(os.path.dirname(HERE)))
sys.path.insert(0, os.path.join(ROOT, "tests", "integration"))
sys.path.insert(0, os.path.join(ROOT, "scripts"))
from harness import Run, check, main  # noqa: E402
from run_frames import frames, read_frame  # noqa: E402


def probe_fronts(run_dir):
    """Rows (t, water front, bead front) in m from the scene's front probes (probes.csv)."""
    import csv
    with open(os.path.join(run_dir, "probes.csv")) as f:
        rows = list(csv.reader(f))
    k_water, k_beads = rows[0].index("water_front [m]"), rows[0].index("bead_front [m]")
    return [(float(r[1]), float(r[k_water]), float(r[k_beads])) for r in rows[1:]
            if r[k_water] != "" and r[k_beads] != ""]


def glass_bead_dam_break(bindir):
    """The README's main job at CI length (until the surge reaches the far wall): water front
    ahead of the bead front, no fluid particle or bead through a wall, the interior fluid
    density (its volume) within 1 % of its reference at every step, the beads' mass exact."""
    _glass_bead_dam_break(bindir, {})


def glass_bead_dam_break_conservative(bindir):
    """The same with the conservative momentum exchange (docs/coupling.md)."""
    _glass_bead_dam_break(bindir, {"momentum": "conservative"}, "momentum exchange: conservative")


def _glass_bead_dam_break(bindir, interaction, *log_lines):
    scene = yaml.safe_load(open(os.path.join(ROOT, "configs", "glass_bead_dam_break.yaml")))
    scene["fluid"]["interaction"].update(interaction)
    scene["time"]["end"] = 0.34
    scene["output"] = {"frame_interval": 0.02, "progress": "off"}
    scene["checkpoint"] = {"interval": 0.2}
    work = os.path.join(os.environ.get("TMPDIR", "/tmp"), "cosim_dam_break_%d.yaml" % os.getpid())
    with open(work, "w") as out:
        yaml.safe_dump(scene, out)
    run = Run(bindir, work)
    os.remove(work)
    run(timeout=600)
    run.expect_exit(0)
    run.expect_log("drag on the solids and its reaction: blended", "initial particle relaxation",
                   *log_lines)
    tank_lo = np.array(scene["geometry"]["tank"]["min"])
    tank_hi = np.array(scene["geometry"]["tank"]["max"])
    dx = scene["fluid"]["particle_spacing"]
    d = scene["solid"]["fill"][0]["diameter"]
    gate_start = scene["geometry"]["gate"]["start_time"]

    rows = probe_fronts(run.run_dir)
    check(len(rows) >= 60, "only %d front samples" % len(rows))
    surging = [r for r in rows if r[0] >= gate_start + 0.04 and r[1] < tank_hi[0] - 2 * dx]
    check(len(surging) >= 5, "the surge was not followed: %s" % rows)
    for t, water, beads in surging:
        check(water >= beads, "at t = %.2f s the bead front (%.4f m) leads the water (%.4f m)"
              % (t, beads, water))
    check(surging[-1][1] > 0.2, "the water front only reached %.3f m" % surging[-1][1])

    ids0, mass0 = None, None
    for _, path in frames(run.run_dir, "solid"):
        x, fields, _ = read_frame(path)
        x = x[:, :len(tank_lo)]
        r = 0.5 * fields["diameter"]
        check(np.all(x - r[:, None] > tank_lo - 0.05 * d) and np.all(x + r[:, None] < tank_hi + 0.05 * d),
              "a bead left the tank in %s" % path)
        mass = np.sum(2500.0 * math.pi * fields["diameter"] ** 3 / 6.0)
        if mass0 is None:
            mass0 = mass
        check(mass == mass0, "bead mass changed: %r -> %r" % (mass0, mass))
    count0 = None
    for _, path in frames(run.run_dir, "fluid"):
        x, _, keep = read_frame(path)
        x = x[keep][:, :len(tank_lo)]
        count0 = count0 or len(x)
        check(len(x) == count0, "fluid particles were lost")
        check(np.all(x > tank_lo) and np.all(x < tank_hi), "a fluid particle left the tank in %s" % path)
    metrics = run.metrics()
    worst = np.max(np.abs(metrics["fluiddensity_error_mean"]))
    print("glass-bead dam break: worst mean density error %.4f, fronts %s" %
          (worst, ["%.2f:%.3f/%.3f" % r for r in rows[::12]]))
    check(worst < 0.01, "the mean interior density error reached %.4f" % worst)
    run.cleanup()


if __name__ == "__main__":
    main(globals())
