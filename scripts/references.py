"""Errors of a run folder against the references of the validation cases: analytic
solutions, experiments and the model's own ODEs. Shared by bench/accuracy_cost and
bench/robustness; each function takes the run folder and the scene (as a dict) it ran."""
import csv
import math
import os

import numpy as np

import run_frames

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), ".."))
DATA = os.path.join(ROOT, "tests", "validation", "data")
G = 9.81


def hydrostatic_error(run, scene):
    """Mean over the frames of the last 0.5 s of the RMS interior pressure error: the error
    at one instant swings between about 0.9 and 2.3 % with round-off (the lattice rearranges
    and its noise is not damped), which would hide the trend of a knob."""
    depth = max(r["max"][-1] for r in scene["fluid"]["regions"])
    rho = scene["fluid"].get("density", 1000.0)
    end = scene["time"]["end"]
    errors = []
    for t, path in run_frames.frames(run, "fluid"):
        if t < end - 0.5 - 1e-9:
            continue
        x, fields, keep = run_frames.read_frame(path)
        interior = keep & (fields["free_surface"] == 0)
        exact = rho * G * (depth - x[interior, 1])
        errors.append(np.sqrt(np.mean((fields["pressure"][interior] - exact) ** 2)) / (rho * G * depth))
    return float(np.mean(errors))


def martin_moyce():
    """T and Z of the a = 2.25 in series with T in [1, 3] (the test's range)."""
    t, z = [], []
    with open(os.path.join(DATA, "martin_moyce_1952.csv")) as f:
        for row in csv.DictReader(line for line in f if not line.startswith("#")):
            if float(row["a_inch"]) == 2.25 and 1.0 <= float(row["T"]) <= 3.0:
                t.append(float(row["T"]))
                z.append(float(row["Z"]))
    return np.array(t), np.array(z)


def dam_break_error(run, scene):
    """Mean |x_front / x_MM - 1| over Martin & Moyce's a = 2.25 in series in T = [1, 3], on
    their clock less the release offset; the column width a is the scene's first region's."""
    a = scene["fluid"]["regions"][0]["max"][0] - scene["fluid"]["regions"][0]["min"][0]
    dx = scene["fluid"]["particle_spacing"]
    series = []
    for t, path in run_frames.frames(run, "fluid"):
        x, _, keep = run_frames.read_frame(path)
        series.append((t * math.sqrt(2 * G / a), (x[keep, 0].max() + 0.5 * dx) / a))
    series = np.array(series)
    t_ref, z_ref = martin_moyce()
    # The experiment's clock runs late (its column was not released at once).
    z = np.interp(t_ref - run_frames.MARTIN_MOYCE_RELEASE_OFFSET, series[:, 0], series[:, 1])
    return float(np.mean(np.abs(z / z_ref - 1.0)))


def porous_dam_break_error(run, scene):
    """The worst of the five profiles' RMS distance (m) from the measured free surface, the
    surface at x read from the frames as the highest particle within 0.75 dx of x that has
    another within 1.5 dx, plus dx / 2. (validation.fluid.PorousDamBreak reads water-level
    probes in-process instead; at dx = 10 mm the two differ by up to 4 mm on a profile's RMS.)"""
    dx = scene["fluid"]["particle_spacing"]
    data = os.path.join(DATA, "liu_1999_porous_dam_break.csv")
    measured = np.loadtxt(data, delimiter=",", comments=("#", "t"))
    frames = run_frames.frames(run, "fluid")
    worst = 0.0
    for t in np.unique(measured[:, 0]):
        _, path = min(frames, key=lambda f: abs(f[0] - t))
        x, _, keep = run_frames.read_frame(path)
        x = x[keep][:, :2]
        # In blocks of rows: the whole distance matrix at 5 mm would take a gigabyte.
        accompanied = np.zeros(len(x), dtype=bool)
        for lo in range(0, len(x), 256):
            block = np.linalg.norm(x[lo:lo + 256, None, :] - x[None, :, :], axis=2)
            accompanied[lo:lo + 256] = (block < 1.5 * dx).sum(axis=1) >= 2  # itself and one more
        errors = []
        for xm, ym in measured[measured[:, 0] == t][:, 1:]:
            near = accompanied & (np.abs(x[:, 0] - xm) <= 0.75 * dx)
            errors.append((x[near, 1].max() + 0.5 * dx if near.any() else 0.0) - ym)
        worst = max(worst, float(np.sqrt(np.mean(np.square(errors)))))
    return worst


def schiller_naumann_terminal_speed(d, rho_s, rho_f, nu):
    weight = (rho_s - rho_f) * math.pi / 6 * d**3 * G
    lo, hi = 0.0, 10.0
    for _ in range(200):
        v = 0.5 * (lo + hi)
        re = v * d / nu
        drag = 3 * math.pi * rho_f * nu * d * v * (1 + 0.15 * re**0.687)
        lo, hi = (v, hi) if drag < weight else (lo, v)
    return 0.5 * (lo + hi)


def settling_error(run, scene):
    bead = scene["solid"]["particles"][0]
    v_exact = schiller_naumann_terminal_speed(bead["diameter"], bead["density"],
                                              scene["fluid"].get("density", 1000.0),
                                              scene["fluid"]["kinematic_viscosity"])
    rows = []
    for t, path in run_frames.frames(run, "solid"):
        if t >= 0.15 - 1e-9:
            x, _, _ = run_frames.read_frame(path)
            rows.append((t, x[0, -1]))
    rows = np.array(rows)
    speed = -np.polyfit(rows[:, 0], rows[:, 1], 1)[0]
    return abs(speed / v_exact - 1.0)


def restitution_error(run, scene):
    first = run_frames.frames(run, "solid")
    _, f0 = first[0]
    _, f1 = first[-1]
    _, v0, _ = run_frames.read_frame(f0)
    _, v1, _ = run_frames.read_frame(f1)
    e = abs(v1["velocity"][0, 0]) / abs(v0["velocity"][0, 0])
    return abs(e / scene["solid"]["contact"]["restitution"] - 1.0)


def packed_bed_error(run, scene):
    """Pressure gradient inside the bed less the hydrostatic part, between a quarter and three
    quarters of its length (as validation.coupled.PackedBed), mean over the frames from 0.1 s,
    against Ergun's for the bed's lattice porosity (touching beads on a square lattice in a
    slab one diameter deep: eps = 1 - pi / 6) at the superficial speed of the bed."""
    fluid = scene["fluid"]
    rho = fluid.get("density", 1000.0)
    mu = rho * fluid["kinematic_viscosity"]
    dx = fluid["particle_spacing"]
    bed = scene["solid"]["fill"][0]
    d, speed = bed["diameter"], abs(bed["velocity"][1])
    eps = 1.0 - math.pi / 6.0
    ergun = 150 * mu * (1 - eps) ** 2 * speed / (eps**3 * d * d) + \
        1.75 * (1 - eps) * rho * speed**2 / (eps**3 * d)
    solid = dict(run_frames.frames(run, "solid"))
    gradients = []
    for t, path in run_frames.frames(run, "fluid"):
        if t < 0.1 - 1e-9:
            continue
        xs, fs, _ = run_frames.read_frame(solid[min(solid, key=lambda s: abs(s - t))])
        lo = np.min(xs[:, 1] - 0.5 * fs["diameter"])
        hi = np.max(xs[:, 1] + 0.5 * fs["diameter"])
        quarter = 0.25 * (hi - lo)
        x, fields, keep = run_frames.read_frame(path)
        y, p = x[keep, 1], fields["pressure"][keep]
        low = np.abs(y - (lo + quarter)) < dx
        high = np.abs(y - (hi - quarter)) < dx
        gradients.append((p[low].mean() - p[high].mean()) / (y[high].mean() - y[low].mean()) - rho * G)
    return abs(float(np.mean(gradients)) / ergun - 1.0)


def gate_force_error(run, scene):
    """The fluid's mean force on the gate (metrics.csv) from 0.2 s until the gate starts to
    rise, against the hydrostatic rho g H^2 / 2 per unit depth (2D)."""
    rho = scene["fluid"].get("density", 1000.0)
    depth = max(r["max"][-1] for r in scene["fluid"]["regions"])
    start = scene["geometry"]["gate"].get("start_time", 0.0)
    m = np.atleast_1d(np.genfromtxt(os.path.join(run, "metrics.csv"), delimiter=",", names=True))
    hold = (m["time"] > 0.2) & (m["time"] <= start)
    return abs(float(np.mean(m["fluidmoving_wall_force_x"][hold])) / (0.5 * rho * G * depth**2) - 1.0)


def seepage_model_fall(scene, h0, end):
    """The fall (m) of the water above a porous layer over `end` s by the model's own ODE
    (Eq. 6 integrated over the column: rho (H + C_r L) du/dt = -rho g (H + L) - w rho L (a u +
    b u |u|), dH/dt = u; w = eps for Eq. 6's resistance, 1 for the volume-averaged forms, whose
    VARANS form has the layer's inertia C_r / eps)."""
    fluid = scene["fluid"]
    zone = fluid["porous_zones"][0]
    eps, d50 = zone["porosity"], zone["d50"]
    nu = fluid.get("kinematic_viscosity", 1e-6)
    resistance = fluid.get("resistance", {})
    form = resistance.get("form", "eq6")
    alpha_c, beta_c = resistance.get("alpha_c", 200.0), resistance.get("beta_c", 1.1)
    length = zone["max"][scene["dimension"] - 1] - zone["min"][scene["dimension"] - 1]
    cr = 1.0 + 0.34 * (1.0 - eps) / eps  # Eq. 7
    a = alpha_c * nu * (1 - eps) ** 2 / (eps**3 * d50**2)  # Eq. 9
    b = beta_c * (1 - eps) / (eps**3 * d50)  # Eq. 10
    weight = eps if form == "eq6" else 1.0
    inertia = cr / eps if form == "varans" else cr
    h, u, step = h0, 0.0, 1e-5
    for _ in range(int(round(end / step))):
        u += step * (-G * (h + length) - weight * length * (a * u + b * u * abs(u))) / (h + inertia * length)
        h += step * u
    return h0 - h


def seepage_error(run, scene):
    """|fall / model fall - 1| of the water above the porous layer over the run, the surface
    the median over the tank's columns (dx wide) of the top particle above the layer."""
    dx = scene["fluid"]["particle_spacing"]
    up = scene["dimension"] - 1  # frames hold three coordinates in 2D too
    top = scene["fluid"]["porous_zones"][0]["max"][up]
    tank = scene["geometry"]["tank"]
    frames = run_frames.frames(run, "fluid")

    def height(path):
        x, _, keep = run_frames.read_frame(path)
        x = x[keep]
        x = x[x[:, up] >= top]
        cells = [int(round((hi - lo) / dx)) for lo, hi in zip(tank["min"][:-1], tank["max"][:-1])]
        index = np.zeros(len(x), dtype=int)
        for a in range(len(cells) - 1, -1, -1):
            k = np.clip(((x[:, a] - tank["min"][a]) / dx).astype(int), 0, cells[a] - 1)
            index = index * cells[a] + k
        tops = np.full(int(np.prod(cells)), -1.0)
        np.maximum.at(tops, index, x[:, up])
        return float(np.median(tops)) + 0.5 * dx - top

    h0 = height(frames[0][1])
    fall = h0 - height(frames[-1][1])
    return abs(fall / seepage_model_fall(scene, h0, frames[-1][0]) - 1.0)
