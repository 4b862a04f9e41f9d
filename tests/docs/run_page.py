#!/usr/bin/python3
"""Runs a documentation page as a script, so that its commands cannot go stale: every fenced
block whose info string is `yaml file=NAME` (or any language with file=NAME) is written to
NAME, and every `sh run` block is run with bash, in order, in a fresh folder that sees the
repository's scripts/, tests/ and the build's bin/ where the page expects them (build/bin/).
A block that exits non-zero fails the page. Then CHECKS, a python script run in that folder,
tests what the commands left there.

Usage: run_page.py PAGE BINDIR [CHECKS]"""
import os
import re
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.abspath(os.path.join(os.path.dirname(__file__), "..", ".."))


def blocks(page):
    """(info string, body) of every fenced block, in order."""
    text = open(page).read()
    return re.findall(r"^```([^\n]*)\n(.*?)^```\s*$", text, flags=re.S | re.M)


def main():
    page, bindir = sys.argv[1], os.path.abspath(sys.argv[2])
    checks = sys.argv[3] if len(sys.argv) > 3 else None
    folder = tempfile.mkdtemp(prefix="cosim_docs_")
    os.makedirs(os.path.join(folder, "build"))
    os.symlink(bindir, os.path.join(folder, "build", "bin"))
    for name in ("scripts", "tests"):
        os.symlink(os.path.join(ROOT, name), os.path.join(folder, name))
    ran = 0
    for info, body in blocks(page):
        words = info.split()
        named = [w[5:] for w in words if w.startswith("file=")]
        if named:
            with open(os.path.join(folder, named[0]), "w") as f:
                f.write(body)
        elif words[:2] == ["sh", "run"]:
            print("$ " + body.strip().replace("\n", "\n  "), flush=True)
            result = subprocess.run(["bash", "-e", "-c", body], cwd=folder, timeout=600)
            if result.returncode != 0:
                sys.exit("%s: a block exited with %d:\n%s" % (page, result.returncode, body))
            ran += 1
    if ran == 0:
        sys.exit("%s has no `sh run` block" % page)
    if checks and subprocess.run(["/usr/bin/python3", os.path.abspath(checks)], cwd=folder).returncode:
        sys.exit("%s: %s failed on what its commands left in %s" % (page, checks, folder))
    shutil.rmtree(folder)
    print("%s: %d blocks ran" % (page, ran))


if __name__ == "__main__":
    main()
