"""Run a command and measure its peak resident memory, not the caller's.

A process forked from a large Python process starts with that process's resident size, and
ru_maxrss keeps the high-water mark across exec: wait4 on a child of a benchmark sweep reports
the sweep's own size whenever that is larger (bench/accuracy_cost read 1,234 MiB for a cosim run
of 46 MiB). So the command is started from a small launcher, a fresh interpreter of about 10
MiB, which waits for it and hands back its rusage: the peak of the command and of the
processes it waited for (cosim's partners), with the launcher's size as the floor.
"""
import os
import subprocess
import sys
import tempfile
import time

_LAUNCHER = r"""
import os, sys
pid = os.fork()
if pid == 0:
    try:
        os.execvp(sys.argv[2], sys.argv[2:])
    finally:
        os._exit(127)
_, status, usage = os.wait4(pid, 0)
with open(sys.argv[1], "w") as f:
    f.write(str(usage.ru_maxrss))
code = os.waitstatus_to_exitcode(status)
sys.exit(code if code >= 0 else 128 - code)
"""


def run(cmd, env=None, stdout=None, stderr=None):
    """Runs cmd; returns (exit status, wall s, peak resident MiB, captured stdout or None).
    stdout and stderr as for subprocess.Popen (subprocess.PIPE captures stdout as text)."""
    with tempfile.TemporaryDirectory() as tmp:
        peak_path = os.path.join(tmp, "peak_kib")
        start = time.monotonic()
        proc = subprocess.Popen([sys.executable, "-c", _LAUNCHER, peak_path, *cmd], env=env,
                                stdout=stdout, stderr=stderr, text=True)
        output, _ = proc.communicate()
        wall = time.monotonic() - start
        peak = float(open(peak_path).read()) / 1024.0 if os.path.exists(peak_path) else float("nan")
    return proc.returncode, wall, peak, output
