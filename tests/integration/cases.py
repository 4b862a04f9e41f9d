#!/usr/bin/python3
"""Integration, fault, restart and scene tests that start real cosim and partner processes.
Usage: cases.py BINDIR CASE   (one ctest test per case, see CMakeLists.txt)."""
import csv
import math
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time

import numpy as np
import yaml

from harness import (SCENES, Run, check, expect_no_children, expect_readable_checkpoint, main,
                     read_h5, same_bits)

G = 9.81
ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def mock_expected(scene_file, lagged):
    """The mocks' discrete answer, step by step: v += dt (g + F/m) with F = -c v held over the
    coupling step (from the state at the start of the step, or of the step before when the
    forces are lagged), and k sub-steps of symplectic Euler for the position."""
    scene = yaml.safe_load(open(os.path.join(SCENES, scene_file)))
    dim = scene["dimension"]
    g = np.array(scene["gravity"], dtype=float)
    fluid = scene["fluid"]
    rho_f = float(fluid.get("density", 1000.0))
    nu = float(fluid.get("kinematic_viscosity", 1e-6))
    dt = float(scene["time"]["dt"])
    steps = int(round(scene["time"]["end"] / dt))
    args = scene["solid"].get("arguments", [])
    k = math.ceil(dt / float(args[args.index("--max-dt") + 1]) * (1 - 1e-12)) if "--max-dt" in args else 1
    h = dt / k
    out = {}
    for p in scene["solid"]["particles"]:
        d, rho_s = float(p["diameter"]), float(p["density"])
        m = rho_s * math.pi * d ** 3 / 6.0
        c = 3.0 * math.pi * rho_f * nu * d
        x = np.array(p["position"], dtype=float)
        v = np.array(p.get("velocity", [0.0] * dim), dtype=float)
        v_prev = v.copy()
        impulse = np.zeros(dim)
        for _ in range(steps):
            force = -c * (v_prev if lagged else v)
            v_prev = v.copy()
            impulse += force * dt
            for _ in range(k):
                v = v + h * (g + force / m)
                x = x + h * v
        out[p["id"]] = (x, v, m, c, impulse)
    return out, steps, k


def compare_to_mock_physics(run, scene_file, lagged, rtol=1e-12):
    expected, steps, k = mock_expected(scene_file, lagged)
    state = run.final_state("solid")
    names = ["x", "y", "z"]
    for i, pid in enumerate(state["ids"]):
        x, v, m, c, _ = expected[int(pid)]
        for a in range(len(x)):
            got_x, got_v = state[names[a]][i], state["v" + names[a]][i]
            check(abs(got_x - x[a]) <= rtol * max(1.0, abs(x[a])),
                  "particle %d %s = %.17g, expected %.17g" % (pid, names[a], got_x, x[a]))
            check(abs(got_v - v[a]) <= rtol * max(1e-3, abs(v[a])),
                  "particle %d v%s = %.17g, expected %.17g" % (pid, names[a], got_v, v[a]))
    metrics = run.metrics()
    check(len(metrics) == steps, "metrics.csv has %d rows for %d steps" % (len(metrics), steps))
    check(np.all(metrics["subcycles"] == k), "subcycles %s, expected %d" %
          (set(metrics["subcycles"]), k))
    for column in ("wall_fluid", "wall_solid", "wall_exchange"):
        check(np.all(metrics[column] >= 0), "metrics column %s has negative times" % column)
    return expected


# ---- integration ----------------------------------------------------------------------------

def integration_mock_pair_serial(bindir):
    run = Run(bindir, "mock_pair_serial.yaml")
    run()
    run.expect_exit(0)
    expected = compare_to_mock_physics(run, "mock_pair_serial.yaml", lagged=False)
    # Settled near the Stokes terminal velocity v = m g / c of the discrete model.
    x, v, m, c, impulse = expected[7]
    check(abs(v[1] + m * G / c) < 1e-3 * m * G / c, "bead 7 did not reach its terminal velocity")
    # Action and reaction: the fluid's momentum is minus the total drag impulse on the beads.
    metrics = run.metrics()
    total = sum(e[4] for e in expected.values())
    check(abs(metrics["fluidmomentum_y"][-1] + total[1]) < 1e-12 * abs(total[1]),
          "fluid momentum %.17g, drag impulse on the solids %.17g" %
          (metrics["fluidmomentum_y"][-1], total[1]))
    frames = sorted(f for f in os.listdir(os.path.join(run.run_dir, "frames")) if f.endswith(".h5"))
    check("solid.xdmf" in os.listdir(os.path.join(run.run_dir, "frames")), "no solid.xdmf")
    check(len([f for f in frames if f.startswith("solid_")]) == 5,
          "expected frames at t = 0, 0.05, 0.1, 0.15, 0.2: %s" % frames)
    run.cleanup()


def integration_mock_pair_parallel(bindir):
    run = Run(bindir, "mock_pair_parallel.yaml")
    run()
    run.expect_exit(0)
    compare_to_mock_physics(run, "mock_pair_parallel.yaml", lagged=True)
    run.cleanup()


def integration_mock_pair_3d_subcycles(bindir):
    run = Run(bindir, "mock_pair_3d_subcycles.yaml")
    run()
    run.expect_exit(0)
    compare_to_mock_physics(run, "mock_pair_3d_subcycles.yaml", lagged=False)
    run.cleanup()


def _same_as_cpp_pair(bindir, scene_file, rtol):
    run = Run(bindir, scene_file)
    run()
    run.expect_exit(0)
    compare_to_mock_physics(run, scene_file, lagged=False, rtol=rtol)
    return run


def integration_python_fluid(bindir):
    run = _same_as_cpp_pair(bindir, "python_fluid.yaml", rtol=1e-12)
    run.expect_log("fluid partner 'mock_fluid.py'", "Stokes drag (Python)")
    run.cleanup()


def integration_tcp_transport(bindir):
    run = _same_as_cpp_pair(bindir, "tcp_transport.yaml", rtol=1e-12)
    run.expect_log("on tcp://127.0.0.1:")
    run.cleanup()
    # address: localhost is bound as 127.0.0.1 (ZeroMQ binds addresses, not host names).
    text = open(os.path.join(SCENES, "tcp_transport.yaml")).read()
    scene = os.path.join(tempfile.mkdtemp(prefix="cosim_it_"), "tcp_localhost.yaml")
    open(scene, "w").write(text.replace("transport: tcp}", "transport: tcp, address: localhost}"))
    run = Run(bindir, scene)
    run()
    run.expect_exit(0)
    run.expect_log("on tcp://127.0.0.1:")
    run.cleanup()
    shutil.rmtree(os.path.dirname(scene), ignore_errors=True)


def integration_curve_transport(bindir):
    run = _same_as_cpp_pair(bindir, "curve_transport.yaml", rtol=1e-12)
    run.cleanup()


def integration_fluid_only_starts_no_solid(bindir):
    run = Run(bindir, "fluid_only.yaml")
    run()
    run.expect_exit(0)
    run.expect_log("no 'solid' section in the scene: no solid process is started")
    check("started solid partner" not in run.log, "a solid partner was started")
    check(len(run.partner_pids()) == 1, "expected exactly one partner process")
    manifest = yaml.safe_load(open(run.latest_manifest()))
    check(list(manifest["partners"]) == ["fluid"], "checkpoint names %s" % list(manifest["partners"]))
    run.cleanup()


def integration_solid_only_starts_no_fluid(bindir):
    run = Run(bindir, "solid_only.yaml")
    run()
    run.expect_exit(0)
    run.expect_log("no 'fluid' section in the scene: no fluid process is started")
    check(len(run.partner_pids()) == 1, "expected exactly one partner process")
    state = run.final_state("solid")
    # Free fall with symplectic Euler: v_n = -g n dt, y_n = y0 - g dt^2 n (n + 1) / 2.
    n, dt = 100, 0.001
    check(abs(state["vy"][0] + G * n * dt) < 1e-12, "vy = %r" % state["vy"][0])
    check(abs(state["y"][0] - (1.0 - G * dt * dt * n * (n + 1) / 2)) < 1e-12, "y = %r" % state["y"][0])
    run.cleanup()


# ---- faults ---------------------------------------------------------------------------------

def _fault(bindir, scene, code, *fragments, within=None):
    run = Run(bindir, scene)
    run(timeout=60)
    run.expect_exit(code)
    run.expect_log(*fragments)
    if within is not None:
        check(run.elapsed < within, "cosim took %.1f s to stop (limit %.1f s)" % (run.elapsed, within))
    expect_no_children(run.partner_pids())
    return run


def fault_partner_exits(bindir):
    run = _fault(bindir, "fault_partner_exits.yaml", 3,
                 "solid partner 'mock_solid'", "exited with status 3",
                 "during step 5 (last completed step 4)")
    m = expect_readable_checkpoint(run)
    check(m["step"] == 4, "latest checkpoint is at step %s, expected 4" % m["step"])
    run.cleanup()


def fault_partner_hangs(bindir):
    run = _fault(bindir, "fault_partner_hangs.yaml", 3,
                 "fluid partner 'mock_fluid'", "sent no reply to 'Advance' within 1 s",
                 "during step 3 (last completed step 2)", within=15)
    m = expect_readable_checkpoint(run)
    check(m["step"] == 2, "latest checkpoint is at step %s, expected 2" % m["step"])
    run.cleanup()


def fault_other_partner_dies(bindir):
    """The solid dies while cosim waits on the (hung) fluid: named within a second or two."""
    run = _fault(bindir, "fault_other_partner_dies.yaml", 3, "solid partner 'mock_solid'",
                 "exited with status 3", "during step 3", within=10)
    run.cleanup()


def fault_oversized_message(bindir):
    """A reply above coupling.max_message_bytes is named as such, with the sender and the
    limit, within seconds (not as a timeout of the reply)."""
    run = _fault(bindir, "fault_oversized_reply.yaml", 3, "fluid partner 'mock_fluid'",
                 "is running but", "larger than the limit of 1000000 bytes",
                 "coupling.max_message_bytes", "during step 3", within=10)
    run.cleanup()


def fault_implausible_stable_step(bindir):
    """A stable step that is not positive, or one that would need more subcycles than the
    protocol allows, stops the run naming the partner (not a cast to 0 or 10^9 subcycles)."""
    run = _fault(bindir, "fault_solid_step_too_small.yaml", 3, "solid partner 'mock_solid'",
                 "max_stable_dt is 1e-12 s", "above the 1000000 a step may have")
    run.cleanup()
    run = _fault(bindir, "fault_fluid_step_negative.yaml", 3, "fluid partner 'mock_fluid'",
                 "max_stable_dt is -1 s; it must be positive")
    run.cleanup()


def fault_wrong_protocol_version(bindir):
    run = _fault(bindir, "fault_wrong_version.yaml", 3, "solid partner 'mock_solid'",
                 "was refused at Hello", "protocol version 99, cosim speaks 1")
    run.cleanup()


def fault_wrong_session_token(bindir):
    """A Hello without the token is refused and does not stop the run (any local process may
    have sent it); the partner's own exit after the refusal does, naming what was refused."""
    run = _fault(bindir, "fault_wrong_token.yaml", 3, "fluid partner 'mock_fluid'",
                 "exited with status", "refused a Hello whose session token does not match")
    run.cleanup()


def _intrude(bindir, endpoints, stop, received):
    """Another local process on both tcp coupling sockets: it sends what a partner would
    (forged replies, an Error, a Hello without the token) and keeps what it is sent."""
    import zmq
    sys.path.insert(0, os.path.join(bindir, "..", "python"))
    from cosim_proto import cosim_pb2 as pb
    context = zmq.Context()
    sockets = []
    for endpoint in endpoints:
        s = context.socket(zmq.DEALER)
        s.setsockopt(zmq.LINGER, 0)
        s.connect(endpoint)
        sockets.append(s)
    forged = []
    e = pb.Envelope(protocol_version=pb.PROTOCOL_VERSION_CURRENT, sequence=1)
    e.hello.protocol_version = pb.PROTOCOL_VERSION_CURRENT
    e.hello.session_token = "guessed"
    forged.append(e.SerializeToString())
    for step in range(0, 1000, 7):
        e = pb.Envelope(protocol_version=pb.PROTOCOL_VERSION_CURRENT, sequence=step + 2)
        e.advance_reply.step = step
        e.advance_reply.time = (step + 1) * 1e-3
        e.advance_reply.max_stable_dt = float("inf")
        e.advance_reply.forces.dimension = 2
        e.advance_reply.forces.ids.extend([7, 3])
        e.advance_reply.forces.fx.extend([float("nan"), 1e9])
        e.advance_reply.forces.fy.extend([1e9, float("nan")])
        forged.append(e.SerializeToString())
    e = pb.Envelope(protocol_version=pb.PROTOCOL_VERSION_CURRENT, sequence=9999)
    e.error.code = pb.Error.CODE_NUMERICAL
    e.error.text = "forged error"
    forged.append(e.SerializeToString())
    k = 0
    while not stop.is_set():
        for s in sockets:
            s.send(forged[k % len(forged)], zmq.NOBLOCK)
            while s.poll(0):
                envelope = pb.Envelope()
                envelope.ParseFromString(s.recv())
                received.append(envelope.WhichOneof("body"))
        k += 1
        time.sleep(0.0005)
    context.destroy(linger=0)


def fault_tcp_intruder_is_ignored(bindir):
    """A local process that connects to a tcp coupling socket is never read nor written to:
    the run ends as it ends without it, and the log says that messages were dropped."""
    import threading
    clean = Run(bindir, "tcp_intruder.yaml", name="clean")
    clean()
    clean.expect_exit(0)
    run = Run(bindir, "tcp_intruder.yaml")
    proc, read = _started(run, lambda t: t.count(" on tcp://127.0.0.1:") == 2)
    endpoints = re.findall(r" on (tcp://127\.0\.0\.1:\d+)", read())
    stop, received = threading.Event(), []
    intruder = threading.Thread(target=_intrude, args=(bindir, endpoints, stop, received))
    intruder.start()
    try:
        out, err = proc.communicate(timeout=120)
    finally:
        stop.set()
        intruder.join()
    run.result, run.log = proc, err
    run.expect_exit(0)
    run.expect_log("dropped a message from another connection")
    check(set(received) <= {"error"},
          "the intruder was sent %s" % sorted(set(received) - {"error"}))
    for role in ("fluid", "solid"):
        same_bits(clean.final_state(role), run.final_state(role), role + " final checkpoint")
    clean.cleanup()
    run.cleanup()


def fault_nan_in_solid_state(bindir):
    run = _fault(bindir, "fault_nan_state.yaml", 3, "solid partner 'mock_solid'",
                 "sent invalid coupling data", "during step 2",
                 "SolidState.vx[0] of particle id 1 is nan")
    run.cleanup()


def fault_partner_reports_error(bindir):
    run = _fault(bindir, "fault_partner_error.yaml", 3, "fluid partner 'mock_fluid'",
                 "reported an error: mock failure injected at step 4", "during step 4")
    run.cleanup()


def fault_missing_executable(bindir):
    run = Run(bindir, "fault_missing_executable.yaml")
    run(timeout=30)
    run.expect_exit(2)
    run.expect_log("solid.executable", "'no_such_solver' was found neither beside cosim")
    check(not run.partner_pids(), "a partner was started")
    run.cleanup()


def _wait_for(proc_log, pattern, within=20.0):
    deadline = time.monotonic() + within
    while time.monotonic() < deadline:
        if pattern(proc_log()):
            return True
        time.sleep(0.05)
    return False


def _started(run, until):
    """Starts cosim on the run and waits until its log holds `until` (a text, or a test of the
    log); returns the process and a reader of the log."""
    proc = run.start()
    log_path = os.path.join(run.run_dir, "cosim.log")
    read = lambda: open(log_path).read() if os.path.exists(log_path) else ""
    ready = until if callable(until) else (lambda t: until in t)
    check(_wait_for(read, ready), "run did not get going: no %r" % until)
    return proc, read


def fault_orchestrator_killed(bindir):
    """cosim killed with SIGKILL: the kernel takes its partners down with it."""
    run = Run(bindir, "fault_long_run.yaml")
    proc, read = _started(run, "checkpoint at step")
    pids = run.partner_pids(read())
    proc.kill()
    proc.wait()
    expect_no_children(pids)
    run.cleanup()


def fault_interrupted_writes_checkpoint(bindir):
    """SIGINT: cosim finishes the step, checkpoints, shuts the partners down, exits 130."""
    run = Run(bindir, "fault_long_run.yaml")
    proc, read = _started(run, "checkpoint at step")
    pids = run.partner_pids(read())
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    check(proc.returncode == 130, "exit code %d, log:\n%s" % (proc.returncode, err))
    check("signal 2 received" in err, "log:\n" + err)
    expect_no_children(pids)
    m = expect_readable_checkpoint(run)
    check(m["step"] > 0, "no step in the final checkpoint")
    run.cleanup()


def fault_signal_while_partner_hangs(bindir):
    """SIGINT while a partner hangs: cosim stops within the grace (not the 60 s timeout), exits
    130, keeps the last checkpoint (step 2) and leaves no process behind."""
    run = Run(bindir, "fault_hang_then_signal.yaml")
    proc, read = _started(run, "checkpoint at step 2")
    pids = run.partner_pids(read())
    time.sleep(0.5)  # the fluid is now hung in step 3
    started = time.monotonic()
    proc.send_signal(signal.SIGINT)
    out, err = proc.communicate(timeout=30)
    elapsed = time.monotonic() - started
    check(proc.returncode == 130, "exit code %d, log:\n%s" % (proc.returncode, err))
    check(elapsed < 6, "cosim took %.1f s to stop after the signal" % elapsed)
    check("had not answered during step 3" in err and "--restart" in err, "log:\n" + err)
    expect_no_children(pids)
    m = expect_readable_checkpoint(run)
    check(m["step"] == 2, "latest checkpoint is at step %s, expected 2" % m["step"])
    run.cleanup()


def fault_stopped_before_any_checkpoint(bindir):
    """A run that stops before its first checkpoint says there is none, and a rerun into the
    same folder starts afresh instead of being refused."""
    run = Run(bindir, "fault_before_first_checkpoint.yaml")
    run(timeout=60)
    run.expect_exit(3)
    run.expect_log("stopped before its first checkpoint: there is none to resume from")
    check("latest.yaml" not in run.log, "the log names a latest.yaml that does not exist")
    again = run(timeout=60)
    check("holds a previous run" not in again.stderr, "the rerun was refused:\n" + again.stderr)
    run.expect_exit(3)  # the same fault again, from a fresh start
    run.expect_log("stopped before its first checkpoint")
    run.cleanup()


# ---- restart --------------------------------------------------------------------------------

def _straight_and_split(bindir, scene, stop_at):
    """The same scene run straight through, and stopped after `stop_at` steps then resumed."""
    straight = Run(bindir, scene, "straight")
    straight()
    straight.expect_exit(0)
    split = Run(bindir, scene, "split")
    split("--stop-at-step", str(stop_at))
    split.expect_exit(0)
    split.expect_log("stopping after step %d" % stop_at)
    first_frames = glob_frames(split.run_dir, "_000000.h5")
    written = {path: os.stat(path).st_mtime_ns for path in first_frames}
    split(restart=split.latest_manifest())
    split.expect_exit(0)
    split.expect_log("restored step %d" % stop_at)
    for path, mtime in written.items():  # InitRequest.resuming: no partner rewrites its t0 frame
        check(os.stat(path).st_mtime_ns == mtime, "the resumed run rewrote %s" % path)
    return straight, split


def glob_frames(run_dir, suffix):
    folder = os.path.join(run_dir, "frames")
    return [os.path.join(folder, n) for n in sorted(os.listdir(folder)) if n.endswith(suffix)]


def _restart_bitwise(bindir, scene, stop_at):
    straight, split = _straight_and_split(bindir, scene, stop_at)
    for role in ("fluid", "solid"):
        a, b = straight.final_state(role), split.final_state(role)
        same_bits(a, b, role + " final checkpoint")
    for name in sorted(os.listdir(os.path.join(straight.run_dir, "frames"))):
        if name.endswith(".h5"):
            same_bits(read_h5(os.path.join(straight.run_dir, "frames", name)),
                      read_h5(os.path.join(split.run_dir, "frames", name)), "frame " + name)
    ma, mb = straight.metrics(), split.metrics()
    check(len(ma) == len(mb) and np.array_equal(ma["time"], mb["time"]),
          "metrics.csv rows differ after the restart")
    straight.cleanup()
    split.cleanup()


def restart_serial_bitwise(bindir):
    _restart_bitwise(bindir, "mock_pair_serial.yaml", 77)


def restart_parallel_bitwise(bindir):
    """The lagged forces are coupling data in flight: they must survive the restart."""
    _restart_bitwise(bindir, "mock_pair_parallel.yaml", 77)


def restart_refuses_corrupt_checkpoint(bindir):
    run = Run(bindir, "mock_pair_serial.yaml")
    run("--stop-at-step", "20")
    run.expect_exit(0)
    manifest = yaml.safe_load(open(run.latest_manifest()))
    solid = os.path.join(os.path.dirname(run.latest_manifest()), manifest["partners"]["solid"]["file"])
    with open(solid, "r+b") as f:
        f.seek(-16, os.SEEK_END)
        f.write(b"\x00corrupted\x00")
    run(restart=run.latest_manifest())
    run.expect_exit(4)
    run.expect_log("restart refused", os.path.realpath(solid).split("/run/")[-1], "checksum")
    check(not run.partner_pids(), "a partner was started for a corrupt checkpoint")
    run.cleanup()


def _edit_manifest(path, old, new):
    text = open(path).read()
    check(old in text, "manifest lacks %r:\n%s" % (old, text))
    open(path, "w").write(text.replace(old, new, 1))


def restart_checks_the_manifest_against_its_files(bindir):
    """A manifest's step and time must be those of the files it names: an unreadable time, an
    edited step or time, or a partner file from another checkpoint (its checksum fixed in the
    manifest) is refused, and no checkpoint is deleted."""
    run = Run(bindir, "isph_dam_break_small.yaml")
    run()
    run.expect_exit(0)
    checkpoints = os.path.join(run.run_dir, "checkpoints")
    before = sorted(n for n in os.listdir(checkpoints) if n.startswith("step_"))
    first = os.path.join(checkpoints, before[0], "manifest.yaml")
    pristine = open(first).read()
    m = yaml.safe_load(pristine)
    for old, new, expected in [
            ("time: " + str(m["time"]), "time: banana", "has time 'banana'"),
            ("step: %d" % m["step"], "step: %d" % (m["step"] + 1), "were written at step %d" % m["step"]),
            ("time: " + str(m["time"]), "time: 0.06", "were written at step")]:
        open(first, "w").write(pristine)
        _edit_manifest(first, old, new)
        run(restart=first)
        run.expect_exit(4)
        run.expect_log("restart refused", expected)
    # The fluid file of the last checkpoint, its checksum written into the first's manifest.
    open(first, "w").write(pristine)
    last = yaml.safe_load(open(os.path.join(checkpoints, "latest.yaml")))
    fluid = os.path.join(checkpoints, before[0], m["partners"]["fluid"]["file"])
    shutil.copy(os.path.join(checkpoints, last["partners"]["fluid"]["file"]), fluid)
    _edit_manifest(first, m["partners"]["fluid"]["checksum"], last["partners"]["fluid"]["checksum"])
    run(restart=first)
    run.expect_exit(4)
    run.expect_log("restart refused", "the file belongs to another checkpoint")
    after = sorted(n for n in os.listdir(checkpoints) if n.startswith("step_"))
    check(after == before, "checkpoints %s after the refusals, %s before" % (after, before))
    run.cleanup()


def restart_keeps_later_checkpoints_until_it_writes_one(bindir):
    """Resuming from an older checkpoint deletes the later ones only once the resumed run has
    written its own: a resumed run that stops at once loses none."""
    run = Run(bindir, "mock_pair_serial.yaml")
    run()
    run.expect_exit(0)
    checkpoints = os.path.join(run.run_dir, "checkpoints")
    before = sorted(n for n in os.listdir(checkpoints) if n.startswith("step_"))
    check(len(before) >= 2, "checkpoints: %s" % before)
    older = os.path.join(checkpoints, before[0], "manifest.yaml")
    step = yaml.safe_load(open(older))["step"]
    run(restart=older, env={"MOCK_SOLID_EXIT_AT_STEP": str(step + 3)})
    run.expect_exit(3)
    run.expect_log("restored step %d" % step, "solid partner 'mock_solid'", "exited")
    after = sorted(n for n in os.listdir(checkpoints) if n.startswith("step_"))
    check(after == before, "checkpoints %s -> %s" % (before, after))
    run(restart=older)  # resumed for real: the later ones are replaced by its own
    run.expect_exit(0)
    check(yaml.safe_load(open(run.latest_manifest()))["step"] == 200, "did not reach the end")
    run.cleanup()


def restart_finds_partners_beside_the_original_scene(bindir):
    """A partner named by a path relative to the scene is found again when the run is resumed,
    whatever the depth of its --output folder."""
    run = Run(bindir, "mock_pair_serial.yaml")
    shutil.copy(os.path.join(bindir, "mock_solid"), os.path.join(run.work, "my_solid"))
    text = open(run.scene).read()
    check("executable: mock_solid" in text, "scene has no mock_solid")
    open(run.scene, "w").write(text.replace("executable: mock_solid", "executable: ./my_solid"))
    run.run_dir = os.path.join(run.work, "deep", "a", "run")
    run("--stop-at-step", "100")
    run.expect_exit(0)
    run(restart=run.latest_manifest())
    run.expect_exit(0)
    run.expect_log("restored step 100", "my_solid")
    run.cleanup()


def restart_refuses_modified_scene(bindir):
    run = Run(bindir, "mock_pair_serial.yaml")
    run("--stop-at-step", "20")
    run.expect_exit(0)
    with open(os.path.join(run.run_dir, "scene.yaml"), "a") as f:
        f.write("# edited after the checkpoint\n")
    run(restart=run.latest_manifest())
    run.expect_exit(4)
    run.expect_log("the scene", "scene.yaml", "checksum")
    run.cleanup()


def restart_dem_bitwise(bindir):
    """The real DEM, with friction, rolling resistance and a moving gate: the contact history
    must survive the checkpoint."""
    straight, split = _straight_and_split(bindir, "dem_column.yaml", 230)
    a, b = straight.final_state("solid"), split.final_state("solid")
    check(len(a["history/partner"]) > 0, "no contact history: the case proves nothing")
    same_bits(a, b, "dem final checkpoint")
    straight.cleanup()
    split.cleanup()


def restart_dem_fixed_bitwise(bindir):
    """Fixed boxes (geometry.boxes) and fixed particles (solid.fill[].fixed): beads drained onto
    glued beads; the restart must be bitwise and the glued beads must not have moved."""
    straight, split = _straight_and_split(bindir, "dem_funnel.yaml", 310)
    a, b = straight.final_state("solid"), split.final_state("solid")
    same_bits(a, b, "dem final checkpoint")
    y = a["position"].reshape(-1, 2)[:, 1]
    check(np.all(np.abs(y[:11] - (0.005 + 1.35e-3)) < 1e-15), "a fixed bead moved: %s" % y[:11])
    check(np.any(y[11:] < 0.03), "no bead left the funnel: the case proves nothing")
    straight.cleanup()
    split.cleanup()


def restart_kinematic_bed_bitwise(bindir):
    """Fixed beads with a velocity (a bed moved through the fluid) with the real fluid: both
    partners resume bitwise, and the beads have moved exactly at their velocity (kinematic: the
    drag the fluid sends them does not move them)."""
    straight, split = _straight_and_split(bindir, "kinematic_bed.yaml", 150)
    for role in ("fluid", "solid"):
        same_bits(straight.final_state(role), split.final_state(role), role + " final checkpoint")
    start = read_h5(os.path.join(straight.run_dir, "frames", "solid_000000.h5"))
    end = straight.final_state("solid")
    drop = start["position"][:, 1] - end["position"].reshape(-1, 2)[:, 1]  # frames hold x, y, z
    check(np.all(np.abs(drop - 0.01 * 0.02) < 1e-12), "the bed did not move at 10 mm/s: %s" % drop[:4])
    check(np.all(end["velocity"].reshape(-1, 2)[:, 1] == -0.01), "a bed bead changed its velocity")
    check(np.any(straight.metrics()["fluidppe_iterations"] > 0), "the fluid did not run")
    straight.cleanup()
    split.cleanup()


# Every scene the project ships also runs as a restart test (as SPHinXsys runs its examples):
# 40 steps straight, and 20 steps, a checkpoint, a resume and 20 more, must end in the same bits
# for every partner. The 3D glass-bead dam break is left out (84 s for 40 steps at its full
# size); its physics is that of the 2D scene.
RESTART_SCENES = sorted(
    [os.path.join("configs", f) for f in os.listdir(os.path.join(ROOT, "configs")) if f.endswith(".yaml")] +
    [os.path.join("configs", "validation", f)
     for f in os.listdir(os.path.join(ROOT, "configs", "validation")) if f.endswith(".yaml")] +
    [os.path.join("tests", "stability", "scenes", f)
     for f in os.listdir(os.path.join(ROOT, "tests", "stability", "scenes")) if f.endswith(".yaml")])
RESTART_SKIPPED = {os.path.join("configs", "glass_bead_dam_break_3d.yaml")}


def restart_every_scene_bitwise(bindir):
    failures = []
    for scene in RESTART_SCENES:
        if scene in RESTART_SKIPPED:
            continue
        path = os.path.join(ROOT, scene)
        straight = Run(bindir, path, "straight")
        straight("--stop-at-step", "40")
        straight.expect_exit(0)
        split = Run(bindir, path, "split")
        split("--stop-at-step", "20")
        split.expect_exit(0)
        split("--stop-at-step", "40", restart=split.latest_manifest())
        split.expect_exit(0)
        split.expect_log("restored step 20")
        roles = yaml.safe_load(open(straight.latest_manifest()))["partners"]
        check(roles, "%s: no partner in the checkpoint" % scene)
        for role in roles:
            try:
                same_bits(straight.final_state(role), split.final_state(role), "%s, %s" % (scene, role))
            except AssertionError as e:
                failures.append(str(e).split("\n")[0])
        straight.cleanup()
        split.cleanup()
    check(not failures, "resumed runs differ from uninterrupted ones:\n" + "\n".join(failures))


def integration_dem_subcycles(bindir):
    run = Run(bindir, "dem_column.yaml")
    run()
    run.expect_exit(0)
    run.expect_log("solid partner 'dem'", "tangential spring with Coulomb slip", "rolling resistance",
                   "moving walls")
    metrics = run.metrics()
    # t_c = pi sqrt(m / 2 / k) for the 2.7 mm glass bead; 20 steps per contact.
    m = 2500 * math.pi * 2.7e-3 ** 3 / 6
    expected = math.ceil(1e-4 / (math.pi * math.sqrt(0.5 * m / 1000) / 20))
    check(np.all(metrics["subcycles"] == expected),
          "subcycles %s, expected %d" % (set(metrics["subcycles"]), expected))
    state = run.final_state("solid")
    y = state["position"].reshape(-1, 2)[:, 1]
    check(np.all(y > 0) and np.all(y < 0.05), "a bead left the tank")
    run.cleanup()


def fault_dem_initial_overlap(bindir):
    run = _fault(bindir, "dem_overlapping.yaml", 3, "solid partner 'dem'",
                 "1 particle pair(s) overlap", "ids 11 and 12: 0.5")
    run.cleanup()


def fault_dem_step_above_limit(bindir):
    run = _fault(bindir, "dem_step_too_large.yaml", 3, "exceeds the stability limit",
                 "use at least", "during step 0")
    run.cleanup()


def restart_isph_bitwise(bindir):
    """The ISPH fluid: positions, velocities and the pressure (the PPE's warm start) must all
    survive the checkpoint."""
    straight, split = _straight_and_split(bindir, "isph_dam_break_small.yaml", 37)
    same_bits(straight.final_state("fluid"), split.final_state("fluid"), "isph final checkpoint")
    straight.cleanup()
    split.cleanup()


def restart_isph_amg_bitwise(bindir):
    """cg_amg keeps its multigrid hierarchy over steps and rebuilds it at each checkpoint, in
    the uninterrupted run too: resumed from a regular checkpoint, the run repeats it bitwise."""
    straight = Run(bindir, "isph_dam_break_small_amg.yaml", "straight")
    straight()
    straight.expect_exit(0)
    first = sorted(d for d in os.listdir(os.path.join(straight.run_dir, "checkpoints"))
                   if d.startswith("step_"))[0]
    stop_at = int(first[len("step_"):])
    check(0 < stop_at < len(straight.metrics()), "first checkpoint at step %d" % stop_at)
    split = Run(bindir, "isph_dam_break_small_amg.yaml", "split")
    split("--stop-at-step", str(stop_at))
    split.expect_exit(0)
    split(restart=split.latest_manifest())
    split.expect_exit(0)
    split.expect_log("restored step %d" % stop_at)
    same_bits(straight.final_state("fluid"), split.final_state("fluid"), "isph final checkpoint")
    ma, mb = straight.metrics(), split.metrics()
    check(np.array_equal(ma["fluidppe_iterations"], mb["fluidppe_iterations"]),
          "the PPE iterations differ after the restart")
    straight.cleanup()
    split.cleanup()


def integration_isph_fluid_only(bindir):
    run = Run(bindir, "isph_dam_break_small.yaml")
    run()
    run.expect_exit(0)
    run.expect_log("fluid partner 'isph'", "pressure projection", "no 'solid' section")
    metrics = run.metrics()
    # Every setting of the run in one file, the defaults the scene left out marked.
    settings = open(os.path.join(run.run_dir, "settings.yaml")).read()
    tolerance = float(yaml.safe_load(settings)["fluid"]["ppe"]["tolerance"])
    check(np.all(metrics["fluidppe_residual"] <= tolerance),
          "a PPE solve stopped above its tolerance %g" % tolerance)
    check(np.all(metrics["fluidppe_iterations"] >= 1), "no PPE iterations recorded")
    frames = os.listdir(os.path.join(run.run_dir, "frames"))
    check("fluid.xdmf" in frames and "fluid_000005.h5" in frames, "frames: %s" % sorted(frames))
    check("  kernel: wendland_c2  # default\n" in settings and "# default" not in
          settings.split("particle_spacing:")[1].split("\n")[0], "settings.yaml:\n" + settings)
    run.expect_log("every setting, defaults marked:")
    run.cleanup()


def fault_isph_ppe_not_converging(bindir):
    run = _fault(bindir, "isph_ppe_not_converging.yaml", 3, "fluid partner 'isph'",
                 "pressure Poisson solve with 'cg_jacobi' failed", "after 1 iterations",
                 "state dumped to")
    dumps = [f for f in os.listdir(os.path.join(run.run_dir, "frames")) if f.startswith("failure_fluid")]
    check(dumps, "no state dump was written")
    run.cleanup()


def fault_isph_speed_bound(bindir):
    run = _fault(bindir, "isph_speed_bound.yaml", 3, "fluid partner 'isph'",
                 "exceeds the bound 0.6 m/s (fluid.max_speed)", "likely cause", "state dumped to")
    dumps = [f for f in os.listdir(os.path.join(run.run_dir, "frames")) if f.startswith("failure_fluid")]
    check(dumps, "no state dump was written")
    expect_readable_checkpoint(run)
    run.cleanup()


def fault_resolution_beyond_memory(bindir):
    """A spacing or a bead size far too small for this machine is refused at Init with the
    estimate and the key, within seconds, instead of std::bad_alloc or a timeout."""
    for scene, fragments in [
            ("fault_huge_fluid.yaml", ["fluid partner 'isph'", "fluid.particle_spacing",
                                       "particles", "GiB", "choose a coarser spacing"]),
            ("fault_huge_bed.yaml", ["solid partner 'dem'", "solid.fill[0]", "beads", "GiB"])]:
        run = _fault(bindir, scene, 3, *fragments, within=20)
        run.cleanup()


def fault_isph_region_outside_tank(bindir):
    run = _fault(bindir, "isph_region_outside_tank.yaml", 3,
                 "isph_region_outside_tank.yaml:11:7: key 'fluid.regions[0]'",
                 "reaches outside the tank")
    run.cleanup()


def restart_coupled_bitwise(bindir):
    """Water and beads with the real partners: the fluid's positions, velocities, pressure and
    masses and the DEM's state with its contact history resume bit for bit."""
    _restart_bitwise(bindir, "coupled_dam_break_small.yaml", 137)


def restart_probes_bitwise(bindir):
    """probes.csv of a run stopped and resumed is the uninterrupted run's, byte for byte; each
    probe is sampled on its own schedule (every step, every 0.5, 1 and 2 ms), its unit in the
    header; and while the gate holds the water, the probes read the still column."""
    straight, split = _straight_and_split(bindir, "coupled_probes.yaml", 137)
    with open(os.path.join(straight.run_dir, "probes.csv"), "rb") as f:
        whole = f.read()
    with open(os.path.join(split.run_dir, "probes.csv"), "rb") as f:
        check(f.read() == whole, "probes.csv of the resumed run differs from the uninterrupted one")
    rows = list(csv.reader(whole.decode().splitlines()))
    header, body = rows[0], rows[1:]
    check(header == ["step", "time [s]", "gauge [m]", "sensor [Pa]", "flow.x [m/s]", "flow.y [m/s]",
                     "load.fluid.x [N/m]", "load.fluid.y [N/m]", "load.beads.x [N/m]",
                     "load.beads.y [N/m]", "floor.fluid.x [N/m]", "floor.fluid.y [N/m]",
                     "floor.beads.x [N/m]", "floor.beads.y [N/m]", "water_front [m]",
                     "bead_front [m]", "bed [m]"],
          "probes.csv header: %s" % header)
    check([int(r[0]) for r in body] == list(range(301)),
          "probes.csv has a row per step from 0 to 300, it has steps %s" % [r[0] for r in body][:5])
    for column, every in (("gauge [m]", 10), ("flow.x [m/s]", 5), ("water_front [m]", 20),
                          ("bead_front [m]", 20), ("sensor [Pa]", 1)):
        k = header.index(column)
        sampled = [int(r[0]) for r in body if r[k] != ""]
        check(sampled == list(range(0, 301, every)),
              "%s sampled at steps %s..., expected every %d" % (column, sampled[:6], every))
    value = lambda step, column: float(body[step][header.index(column)])
    rho_g = 1000 * G
    # Before the gate opens (step 100): the water 0.045 m deep against the gate at x = 0.03 m
    # (the gauge within half a spacing, 1.5 mm; the gate's load the hydrostatic rho g H^2 / 2
    # within 10 %, the settling beads' excess pore pressure included); the fronts at the gate.
    check(abs(value(90, "gauge [m]") - 0.045) < 0.0015, "gauge %s" % value(90, "gauge [m]"))
    load = value(90, "load.fluid.x [N/m]")
    check(abs(load / (0.5 * rho_g * 0.045 ** 2) - 1) < 0.1, "gate load %.3f N/m" % load)
    check(abs(value(80, "water_front [m]") - 0.03) < 0.0015, "water front before the release")
    check(value(80, "bead_front [m]") <= 0.03 + 1e-9, "bead front beyond the gate")
    check(math.isnan(value(0, "load.fluid.x [N/m]")), "a force at t = 0, before any step")
    # The water presses on the floor with at least its hydrostatic load rho g H W (0.045 m deep,
    # 0.03 m wide) and at most that plus the submerged weight of the 60 settling beads, which
    # their drag passes to the water (a 2D bead: a sphere per slab one diameter deep).
    hydrostatic = rho_g * 0.045 * 0.03
    submerged = 60 * (2500 - 1000) * G * math.pi / 6 * 2.7e-3 ** 2
    floor = -value(90, "floor.fluid.y [N/m]")
    check(hydrostatic * 0.98 < floor < (hydrostatic + submerged) * 1.02,
          "the water's load on the floor %.3f N/m, outside [%.3f, %.3f]" %
          (floor, hydrostatic, hydrostatic + submerged))
    # After it: the water runs out ahead of the beads.
    check(value(300, "water_front [m]") > value(300, "bead_front [m]") > 0.03,
          "fronts at the end: water %s, beads %s" % (value(300, "water_front [m]"),
                                                    value(300, "bead_front [m]")))
    straight.cleanup()
    split.cleanup()


def fault_probe_not_measured(bindir):
    """A probe that the partner cannot measure stops the run at the start, naming both."""
    run = _fault(bindir, "fault_probe_not_measured.yaml", 1, "the scene's probe 'sensor' needs the "
                 "fluid partner", "fluid partner 'mock_fluid'", "the 'probes' capability")
    run.cleanup()


def integration_coupled_schemes_agree(bindir):
    """The parallel scheme (solid one step behind on the forces) and fixed DEM subcycles run the
    real partners to the same physics as the serial scheme: the beads' centroid within a tenth
    of a diameter (single beads of a loose packing part ways through their collisions)."""
    serial = Run(bindir, "coupled_dam_break_small.yaml", "serial")
    serial()
    serial.expect_exit(0)
    serial.expect_log("drag on the solids and its reaction: blended",
                      "buoyancy on the solids: -V_s grad p", "initial particle relaxation",
                      "DEM substeps per coupling step")
    # The forces on the walls and the gate reach metrics.csv from both partners (the values are
    # checked by validation.fluid.GateForce and dem.WallForce; this short run is mostly the
    # start-up transient of docs/validation.md), and scripts/plot draws them.
    rows = list(csv.DictReader(open(os.path.join(serial.run_dir, "metrics.csv"))))
    keys = ("fluid.wall_force_y", "fluid.moving_wall_force_x", "solid.wall_force_y",
            "solid.moving_wall_force_x")
    check(all(k in rows[0] for k in keys), "no wall-force columns in metrics.csv: %s" % sorted(rows[0]))
    for k in keys:
        values = np.array([float(r[k]) for r in rows])
        check(np.all(np.isfinite(values)) and np.any(values != 0.0), "%s: %s" % (k, values[:5]))
    png = os.path.join(serial.work, "forces.png")
    plot = subprocess.run(["/usr/bin/python3", os.path.join(ROOT, "scripts/plot"), "forces",
                           serial.run_dir, "-o", png], capture_output=True, text=True)
    check(plot.returncode == 0 and os.path.getsize(png) > 10000, "no figure: " + plot.stderr)
    text = open(serial.scene).read()
    with open(serial.scene, "w") as out:
        out.write(text.replace("scheme: serial", "scheme: parallel, subcycles: 12"))
    parallel = Run(bindir, serial.scene, "parallel")
    parallel()
    parallel.expect_exit(0)
    a, b = serial.final_state("solid"), parallel.final_state("solid")
    moved = np.max(np.abs(a["position"] - read_h5_initial(serial)))
    check(moved > 1e-3, "the beads did not move (%g m)" % moved)
    gap = np.linalg.norm(a["position"].mean(axis=0) - b["position"].mean(axis=0))
    check(gap < 0.27e-3, "serial and parallel bead centroids differ by %g m" % gap)
    serial.cleanup()
    parallel.cleanup()


def read_h5_initial(run):
    return read_h5(os.path.join(run.run_dir, "frames", "solid_000000.h5"))["position"][:, :2]


def restart_from_an_older_checkpoint(bindir):
    """Resuming from a checkpoint that is not the newest: the later checkpoints (the part of
    the run being redone) are dropped, and the run ends with a valid latest.yaml."""
    run = Run(bindir, "mock_pair_serial.yaml")
    run()
    run.expect_exit(0)
    folders = sorted(f for f in os.listdir(os.path.join(run.run_dir, "checkpoints")) if f.startswith("step_"))
    check(len(folders) == 3, "expected three kept checkpoints, found %s" % folders)
    older = os.path.join(run.run_dir, "checkpoints", folders[0], "manifest.yaml")
    run(restart=older)
    run.expect_exit(0)
    m = expect_readable_checkpoint(run)
    check(m["step"] == 200, "latest checkpoint at step %s" % m["step"])
    run.cleanup()


def scene_refuses_to_mix_runs(bindir):
    run = Run(bindir, "solid_only.yaml")
    run()
    run.expect_exit(0)
    run()
    run.expect_exit(2)
    run.expect_log("holds a previous run", "--overwrite")
    run("--overwrite")
    run.expect_exit(0)
    run.cleanup()


def scene_refuses_a_run_folder_path_too_long(bindir):
    """A run folder whose files could not be written is refused before anything starts (it
    would otherwise end in a raw filesystem error at the first checkpoint)."""
    run = Run(bindir, "solid_only.yaml")
    for folder, fragment in [(os.path.join(run.work, "x" * 300), "more than the file system's"),
                             (os.path.join(run.work, *(["y" * 200] * 25)), "characters long")]:
        result = subprocess.run([run.cosim, run.scene, "--output", folder], capture_output=True,
                                text=True, timeout=60)
        check(result.returncode == 2 and fragment in result.stderr and
              "choose another with --output" in result.stderr,
              "exit %d:\n%s" % (result.returncode, result.stderr))
    run.cleanup()


def scene_overwrite_deletes_only_what_cosim_wrote(bindir):
    """--overwrite replaces the previous run's files and keeps a user's files in the folder,
    in frames/ too; a scene.yaml that cosim did not write is not replaced."""
    run = Run(bindir, "solid_only.yaml")
    run()
    run.expect_exit(0)
    old_frames = sorted(os.listdir(os.path.join(run.run_dir, "frames")))
    check(any(n.endswith(".h5") for n in old_frames), "no frames: %s" % old_frames)
    mine = [os.path.join(run.run_dir, "notes.txt"), os.path.join(run.run_dir, "frames", "mine.h5"),
            os.path.join(run.run_dir, "checkpoints", "keep", "a.txt")]
    for path in mine:
        os.makedirs(os.path.dirname(path), exist_ok=True)
        open(path, "w").write("the user's\n")
    stale = os.path.join(run.run_dir, "frames", old_frames[0])
    run("--overwrite")
    run.expect_exit(0)
    run.expect_log("cosim has no record of writing are kept")
    for path in mine:
        check(os.path.exists(path) and open(path).read() == "the user's\n", "lost " + path)
    check(os.path.exists(stale), "the new run wrote no frame %s" % stale)
    record = open(os.path.join(run.run_dir, ".cosim-files")).read().split()
    check("notes.txt" not in record and "frames/mine.h5" not in record,
          "the record names the user's files: %s" % record)
    # A folder whose scene.yaml is the user's is refused, the file untouched.
    other = os.path.join(run.work, "other")
    os.makedirs(other)
    open(os.path.join(other, "scene.yaml"), "w").write("# the user's\n")
    result = subprocess.run([run.cosim, run.scene, "--output", other], capture_output=True,
                            text=True, timeout=60)
    check(result.returncode == 2 and "holds a scene.yaml that cosim did not write" in
          result.stderr, "exit %d:\n%s" % (result.returncode, result.stderr))
    check(open(os.path.join(other, "scene.yaml")).read() == "# the user's\n", "scene replaced")
    run.cleanup()


# ---- scene ----------------------------------------------------------------------------------

def scene_every_bad_scene_is_refused_naming_file_line_and_key(bindir):
    """Each scene under scenes/bad/ holds one mistake and says in its first line how it must be
    refused: the exit status, and the line and key the message names (the line is the one the
    mistake is on). Nothing may be left running."""
    folder = os.path.join(SCENES, "bad")
    names = sorted(n for n in os.listdir(folder) if n.endswith(".yaml"))
    check(len(names) >= 40, "only %d bad scenes" % len(names))
    failures = []
    for name in names:
        path = os.path.join(folder, name)
        with open(path, "rb") as f:
            header = f.readline().decode()
        m = re.match(r"# refused: exit (\d+), line (\d+), key (\S+) ", header)
        check(m, "%s: no '# refused:' header" % name)
        code, line, key = int(m.group(1)), int(m.group(2)), m.group(3)
        run = Run(bindir, path)
        result = run(timeout=60)
        log = result.stderr
        where = "%s:%d:" % (name, line)
        if result.returncode != code or where not in log or (key != "-" and "key '%s'" % key not in log):
            failures.append("%s: exit %d (expected %d), log:\n%s" % (name, result.returncode, code,
                                                                    log[-600:]))
        if run.partner_pids():
            expect_no_children(run.partner_pids())
        run.cleanup()
    check(not failures, "\n".join(failures))


def scene_cli_refuses_bad_scene(bindir):
    run = Run(bindir, "bad_scene_typo.yaml")
    run()
    run.expect_exit(2)
    run.expect_log("bad_scene_typo.yaml:10:3: key 'fluid.densty': unknown key 'densty' in section "
                   "'fluid'; did you mean 'density'?",
                   "no partner was started")
    check(not os.path.exists(run.run_dir), "a run folder was created for a refused scene")
    run.cleanup()


def scene_foreign_partner_checks_its_own_section(bindir):
    """A partner that is not a built-in one owns its section: cosim checks the partner keys,
    starts it, and the partner's refusal at Init names the file, line and key."""
    run = Run(bindir, "foreign_partner_typo.yaml")
    run()
    run.expect_exit(3)
    run.expect_log("fluid partner 'mock_fluid'", "foreign_partner_typo.yaml:9:3: key "
                   "'fluid.densty': unknown key 'densty' in section 'fluid'; did you mean "
                   "'density'?")
    expect_no_children(run.partner_pids())
    run.cleanup()


def bench_accuracy_cost_pipeline(bindir):
    """The accuracy-cost sweep end to end on its cheapest case (the DEM restitution, 8 runs
    through cosim): every run recorded, the errors and the observed order of velocity Verlet
    right, the table and the Pareto figure written. Checks the tooling, not the timings."""
    import tempfile
    root = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))
    with tempfile.TemporaryDirectory() as tmp:
        env = dict(os.environ, COSIM_BIN=bindir)
        out = subprocess.run(["/usr/bin/python3", os.path.join(root, "bench/accuracy_cost/run.py"),
                              "--quick", "--cases", "restitution", "--out", os.path.join(tmp, "ac")],
                             env=env, capture_output=True, text=True)
        check(out.returncode == 0, "the sweep failed:\n" + out.stdout + out.stderr)
        rows = list(csv.DictReader(open(os.path.join(tmp, "accuracy_cost.csv"))))
        check(len(rows) == 8 and all(r["status"] == "ok" for r in rows),
              "expected 8 finished runs: %s" % [(r["knob"], r["value"], r["status"]) for r in rows])
        error = {(r["knob"], r["value"]): float(r["error"]) for r in rows}
        check(error[("steps_per_contact", "100")] < 5e-4, "e at 100 steps per contact: %s" % error)
        check(error[("steps_per_contact", "5")] > 10 * error[("steps_per_contact", "20")],
              "the error does not fall with the step: %s" % error)
        table = open(os.path.join(tmp, "accuracy_cost.md")).read()
        order = [line for line in table.splitlines() if line.startswith("| restitution | steps_per_contact |")]
        check(order and 1.8 < float(order[0].split("|")[3]) < 2.2, "observed order: %s" % order)
        png = os.path.join(tmp, "pareto.png")
        plot = subprocess.run(["/usr/bin/python3", os.path.join(root, "scripts/plot"), "pareto",
                               os.path.join(tmp, "accuracy_cost.csv"), "-o", png],
                              capture_output=True, text=True)
        check(plot.returncode == 0 and os.path.getsize(png) > 10000, "no figure: " + plot.stderr)


if __name__ == "__main__":
    main(globals())
