#!/usr/bin/env python3
"""`ptvr render` and VTK's vtkProjectedTetrahedraMapper as whole processes, side by side.

A benchmark, never a test dependency. Each run is one process that starts, reads the
mesh, renders one 512x512 frame from the same view (azimuth 30, elevation 25, ptvr's
default transfer function and unit distance) and writes a PNG: what a user waits for.
The two alternate, run by run, so that a noisy machine slows both alike; the medians
of wall time, CPU time (user + system, all threads) and peak memory are printed.

    python3 tools/vtk-peer/whole_process.py /tmp/ptvr-kuhn55.vtu --array field --runs 5
    python3 tools/vtk-peer/whole_process.py MESH.vtu --array A -- --renderer reference

Arguments after `--` go to `ptvr render`. VTK runs from /work/vtk-venv (setup.sh next
to this file makes it); --vtk-python points elsewhere.
"""
import argparse
import os
import statistics
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))
ROOT = os.path.normpath(os.path.join(HERE, "..", ".."))


def run(cmd):
    """Wall seconds, CPU seconds and peak resident MiB of one process (through wait4)."""
    t = time.perf_counter()
    p = subprocess.Popen(cmd, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    _, status, usage = os.wait4(p.pid, 0)
    wall = time.perf_counter() - t
    err = p.stderr.read().decode(errors="replace")
    p.stderr.close()
    if os.waitstatus_to_exitcode(status) != 0:
        sys.exit(f"failed ({os.waitstatus_to_exitcode(status)}): {' '.join(cmd)}\n{err}")
    return wall, usage.ru_utime + usage.ru_stime, usage.ru_maxrss / 1024.0


def main():
    argv = sys.argv[1:]
    extra = []
    if "--" in argv:
        i = argv.index("--")
        argv, extra = argv[:i], argv[i + 1:]
    p = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    p.add_argument("mesh")
    p.add_argument("--array", required=True, help="the point array both render")
    p.add_argument("--runs", type=int, default=3, help="runs of each (default 3)")
    p.add_argument("--size", type=int, default=512)
    p.add_argument("--ptvr", default=os.path.join(ROOT, "build", "release", "ptvr"))
    p.add_argument("--vtk-python", default="/work/vtk-venv/bin/python")
    args = p.parse_args(argv)

    out = tempfile.mkdtemp(prefix="ptvr-whole-")
    ptvr = [args.ptvr, "render", args.mesh, "--array", args.array, "--size", f"{args.size},{args.size}",
            "--azimuth", "30", "--elevation", "25", "-o", os.path.join(out, "ptvr.png")] + extra
    vtk = [args.vtk_python, os.path.join(HERE, "vtk_pt_frame.py"), args.mesh, "--array", args.array,
           "--size", str(args.size), "--frames", "0", "-o", os.path.join(out, "vtk.png")]
    results = {"ptvr": [], "vtk": []}
    for r in range(args.runs):
        for name, cmd in (("ptvr", ptvr), ("vtk", vtk)):
            results[name].append(run(cmd))
            w, c, m = results[name][-1]
            print(f"run {r + 1} {name:4s}: {w:6.2f} s wall, {c:6.2f} s CPU, {m:7.0f} MiB", file=sys.stderr)

    def med(name, k):
        return statistics.median(x[k] for x in results[name])

    print(f"{args.mesh}, {args.size}x{args.size}, median of {args.runs} runs each (images in {out})")
    print(f"{'':6s} {'wall s':>8s} {'CPU s':>8s} {'peak MiB':>9s}")
    for name in ("ptvr", "vtk"):
        print(f"{name:6s} {med(name, 0):8.2f} {med(name, 1):8.2f} {med(name, 2):9.0f}")
    print(f"VTK / ptvr: {med('vtk', 0) / med('ptvr', 0):.2f}x wall, {med('vtk', 1) / med('ptvr', 1):.2f}x CPU")
    print("ptvr: " + " ".join(ptvr))


if __name__ == "__main__":
    main()
