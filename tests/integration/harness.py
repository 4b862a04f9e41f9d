"""Helpers for the integration tests: run cosim on a scene in a fresh folder and read back
what it wrote. Used by cases.py; runs with Debian's /usr/bin/python3."""
import glob
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import zlib

import h5py
import numpy as np
import yaml

HERE = os.path.dirname(os.path.abspath(__file__))
SCENES = os.path.join(HERE, "scenes")


class Failure(AssertionError):
    pass


def check(condition, message):
    if not condition:
        raise Failure(message)


class Run:
    """One cosim invocation in its own temporary folder."""

    def __init__(self, bindir, scene, name=None):
        self.bindir = bindir
        self.cosim = os.path.join(bindir, "cosim")
        self.work = tempfile.mkdtemp(prefix="cosim_it_")
        self.scene = os.path.join(self.work, os.path.basename(scene))
        shutil.copy(os.path.join(SCENES, scene) if not os.path.isabs(scene) else scene, self.scene)
        self.run_dir = os.path.join(self.work, name or "run")
        self.result = None

    def __call__(self, *args, timeout=120, restart=None, env=None):
        cmd = [self.cosim]
        if restart:
            cmd += ["--restart", restart]
        else:
            cmd += [self.scene, "--output", self.run_dir]
        cmd += list(args)
        started = time.monotonic()
        self.result = subprocess.run(cmd, cwd=self.work, capture_output=True, text=True,
                                     timeout=timeout,
                                     env=None if env is None else dict(os.environ, **env))
        self.elapsed = time.monotonic() - started
        self.log = self.result.stderr
        return self.result

    def start(self, *args):
        cmd = [self.cosim, self.scene, "--output", self.run_dir] + list(args)
        return subprocess.Popen(cmd, cwd=self.work, stdout=subprocess.PIPE,
                                stderr=subprocess.PIPE, text=True)

    def expect_exit(self, code):
        check(self.result.returncode == code,
              "cosim exited with %d, expected %d; its log:\n%s" %
              (self.result.returncode, code, self.log))

    def expect_log(self, *fragments):
        for f in fragments:
            check(f in self.log, "log lacks %r; its log:\n%s" % (f, self.log))

    def partner_pids(self, text=None):
        return [int(p) for p in re.findall(r"started \w+ partner \S+ \(pid (\d+)\)",
                                           text if text is not None else self.log)]

    def latest_manifest(self):
        return os.path.join(self.run_dir, "checkpoints", "latest.yaml")

    def final_state(self, role):
        """Datasets of the partner's newest checkpoint file, by name."""
        manifest = yaml.safe_load(open(self.latest_manifest()))
        path = os.path.join(os.path.dirname(self.latest_manifest()),
                            manifest["partners"][role]["file"])
        return read_h5(path)

    def metrics(self):
        return np.genfromtxt(os.path.join(self.run_dir, "metrics.csv"), delimiter=",",
                             names=True)

    def cleanup(self):
        shutil.rmtree(self.work, ignore_errors=True)


def read_h5(path):
    out = {}
    with h5py.File(path, "r") as h:
        def visit(name, obj):
            if isinstance(obj, h5py.Dataset):
                out[name] = obj[()]
        h.visititems(visit)
        for k, v in h.attrs.items():
            out["@" + k] = v
    return out


def same_bits(a, b, what):
    check(set(a) == set(b), "%s: different datasets %s vs %s" % (what, sorted(a), sorted(b)))
    for k in a:
        x, y = np.asarray(a[k]), np.asarray(b[k])
        check(x.shape == y.shape and x.tobytes() == y.tobytes(),
              "%s: dataset %s differs:\n%s\n%s" % (what, k, x, y))


def alive(pid):
    """True while the process exists and is not a zombie."""
    try:
        with open("/proc/%d/stat" % pid) as f:
            return f.read().split(")")[-1].split()[0] != "Z"
    except FileNotFoundError:
        return False


def expect_no_children(pids, within=3.0):
    deadline = time.monotonic() + within
    while time.monotonic() < deadline and any(alive(p) for p in pids):
        time.sleep(0.05)
    check(pids, "no partner pid was logged")
    check(not any(alive(p) for p in pids), "partner processes still alive: %s" %
          [p for p in pids if alive(p)])


def checksum(path):
    crc = 0
    with open(path, "rb") as f:
        crc = zlib.crc32(f.read(), crc)
    return "crc32:%08x" % (crc & 0xFFFFFFFF)


def expect_readable_checkpoint(run):
    manifest_path = run.latest_manifest()
    check(os.path.exists(manifest_path), "no checkpoint manifest at %s" % manifest_path)
    folder = os.path.dirname(manifest_path)
    m = yaml.safe_load(open(manifest_path))
    files = [m["coupling"]] + list(m["partners"].values())
    for f in files:
        path = os.path.join(folder, f["file"])
        check(checksum(path) == f["checksum"], "checkpoint file %s does not match" % path)
        read_h5(path)
    return m


def main(cases):
    """Runs the case named on the command line (after the bin folder) from `cases`, a module's
    globals(): exit 0 when it passes, 1 with the reason when it fails."""
    bindir, case = sys.argv[1], sys.argv[2]
    try:
        cases[case](bindir)
    except Failure as e:
        print("FAILED: %s\n%s" % (case, e), file=sys.stderr)
        sys.exit(1)
    print("passed: " + case)
