#!/usr/bin/env python3
"""Issue #20's targets: what a frame costs from Python against the CLI, and how often a
NumPy mesh is copied on the way to the GPU.

    build/release/ptvr_make_grid 55 /tmp/kuhn55.vtu
    PYTHONPATH=build/release/python /usr/bin/python3 bench/python_overhead.py [--runs 5]

1. Cold frame, each side in fresh processes, alternated, medians:
   CLI     `ptvr render ... --stats`: its "frame" line, the wall time of the frame call
           (scene, renderer and its GL context, every phase), as scene::FrameRenderer times it;
   Python  the wall time of the ptvr.render() call on a mesh read before it (keywords to
           options, the hand-off to the render thread, the same frame call, the image as NumPy).
2. Warm frames in one Python process (the renderer and context kept): render() wall time
   against the frame call's own time inside it (stats["frame_seconds"]): the overhead
   Python adds per frame.
3. Copies: a NumPy-built mesh of the same size; the process's resident set (VmRSS, and
   VmHWM for the peak) after each step, against the arrays' sizes.
"""
import argparse
import json
import os
import re
import statistics
import subprocess
import sys
import time

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
EXE = os.path.join(ROOT, "build", "release", "ptvr")
MESH = "/tmp/kuhn55.vtu"
VIEW = ["--size", "512,512", "--azimuth", "30", "--elevation", "25", "--array", "field"]
KW = dict(size=(512, 512), azimuth=30, elevation=25, array="field")

PY_COLD = """
import sys, time, json, ptvr
mesh = ptvr.read(sys.argv[1], array="field")
t0 = time.perf_counter()
image, stats = ptvr.render(mesh, size=(512, 512), azimuth=30, elevation=25, stats=True)
t1 = time.perf_counter()
print(json.dumps({"wall": t1 - t0, "frame": stats["frame_seconds"]}))
"""


PY_COPIES = """
import ctypes
import numpy as np, ptvr

class MallInfo2(ctypes.Structure):
    _fields_ = [(n, ctypes.c_size_t) for n in ("arena", "ordblks", "smblks", "hblks", "hblkhd", "usmblks",
                                               "fsmblks", "uordblks", "fordblks", "keepcost")]

libc = ctypes.CDLL(None)
libc.mallinfo2.restype = MallInfo2

def heap():  # MiB of the C heap in use, every arena and mmap'd block (NumPy's and ptvr's)
    m = libc.mallinfo2()
    return (m.uordblks + m.hblkhd) / 1048576.0

def peak():  # MiB: the process's peak resident set
    f = dict(l.split(":", 1) for l in open("/proc/self/status"))
    return int(f["VmHWM"].split()[0]) / 1024.0

def kuhn(n, fdtype, idtype):  # the mesh ptvr_make_grid N writes: n^3 cubes, 6 tets each
    g = np.linspace(0.0, 1.0, n + 1)
    x, y, z = np.meshgrid(g, g, g, indexing="ij")
    points = np.stack([x.ravel(), y.ravel(), z.ravel()], axis=1).astype(fdtype)
    idx = np.arange((n + 1) ** 3).reshape(n + 1, n + 1, n + 1)
    c = [idx[i:i + n, j:j + n, k:k + n].ravel() for i in (0, 1) for j in (0, 1) for k in (0, 1)]
    paths = [(4, 6, 7), (4, 5, 7), (2, 6, 7), (2, 3, 7), (1, 5, 7), (1, 3, 7)]
    tets = np.concatenate([np.stack([c[0], c[a], c[b], c[d]], axis=1) for a, b, d in paths]).astype(idtype)
    s = (np.sin(6 * points[:, 0]) * np.cos(5 * points[:, 1]) + points[:, 2]).astype(fdtype)
    return points, tets, s

mib = 1 / 1048576.0
meshes = []
for fdtype, idtype in ((np.float32, np.int32), (np.float64, np.int64)):
    points, tets, s = kuhn(55, fdtype, idtype)
    given = (points.nbytes + tets.nbytes + s.nbytes) * mib
    own = (len(points) * (12 + 4) + len(tets) * 16) * mib  # float offsets, uint32 x4, float
    before = heap()
    meshes.append(ptvr.Mesh(points, tets, {"field": s}))
    print(f"ptvr.Mesh from {np.dtype(fdtype).name}/{np.dtype(idtype).name} arrays of {given:.1f} MiB "
          f"({len(tets)} tets): heap +{heap() - before:.1f} MiB; the mesh's own copy is {own:.1f} MiB")
import sys
if sys.argv[1] == "file":  # the same frame of the mesh ptvr read itself, as `ptvr render` does
    del meshes, points, tets, s
    mesh = ptvr.read(sys.argv[2], array="field")
else:
    mesh = meshes[0]
before, peak_before = heap(), peak()
image, stats = ptvr.render(mesh, size=(512, 512), azimuth=30, elevation=25, stats=True)
gpu = stats["counters"].get("gpu bytes", -1) * mib
print(f"first render of the {sys.argv[1]} mesh: heap +{heap() - before:.1f} MiB kept, peak resident {peak_before:.1f} -> "
      f"{peak():.1f} MiB; the renderer's GPU buffers ('gpu bytes') {gpu:.1f} MiB (llvmpipe keeps them in "
      f"host memory; the GL context and its JIT are the rest)")
"""


def cli_cold():
    r = subprocess.run([EXE, "render", MESH, "-o", "/tmp/ptvr-overhead.exr", "--stats", *VIEW],
                       capture_output=True, text=True, check=True)
    return float(re.search(r"frame\s+([0-9.]+) ms", r.stderr).group(1)) / 1e3


def python_cold():
    r = subprocess.run([sys.executable, "-c", PY_COLD, MESH], capture_output=True, text=True, check=True,
                       env=dict(os.environ))
    return json.loads(r.stdout.strip().splitlines()[-1])


def rss():
    fields = {}
    with open("/proc/self/status") as f:
        for line in f:
            key, _, value = line.partition(":")
            if key in ("VmRSS", "VmHWM"):
                fields[key] = int(value.split()[0]) / 1024.0
    return fields


def frame_costs(runs, warm):
    # 1. cold frames, alternated
    cli, py, py_inner = [], [], []
    for _ in range(runs):
        cli.append(cli_cold())
        p = python_cold()
        py.append(p["wall"])
        py_inner.append(p["frame"])
    c, p, pi = statistics.median(cli), statistics.median(py), statistics.median(py_inner)
    print(f"cold frame, median of {runs} (s): CLI {c:.3f}   Python render() {p:.3f}   "
          f"(its frame call {pi:.3f})   Python/CLI = {p / c:.3f}")
    print("  CLI runs:", " ".join(f"{x:.3f}" for x in cli))
    print("  Python runs:", " ".join(f"{x:.3f}" for x in py))

    # 2. warm frames: new azimuth every frame, so each one sorts again
    import ptvr
    mesh = ptvr.read(MESH, array="field")
    ptvr.render(mesh, **KW)
    walls, inner = [], []
    for k in range(warm):
        t0 = time.perf_counter()
        _, stats = ptvr.render(mesh, stats=True, **dict(KW, azimuth=30 + k + 1))
        walls.append(time.perf_counter() - t0)
        inner.append(stats["frame_seconds"])
    w, i = statistics.median(walls), statistics.median(inner)
    over = statistics.median([a - b for a, b in zip(walls, inner)])
    print(f"warm frame, median of {warm} (s): render() {w:.4f}   frame call {i:.4f}   "
          f"Python's own part {over * 1e3:.2f} ms ({over / i * 100:.2f}%)")
    del mesh


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--warm", type=int, default=5)
    ap.add_argument("--copies-only", action="store_true", help="only part 3")
    args = ap.parse_args()
    if not os.path.exists(MESH):
        subprocess.run([os.path.join(ROOT, "build", "release", "ptvr_make_grid"), "55", MESH], check=True)

    if not args.copies_only:
        frame_costs(args.runs, args.warm)

    # 3. copies of a NumPy mesh, in a fresh process (nothing read or rendered before)
    for source in ("numpy", "file"):
        r = subprocess.run([sys.executable, "-c", PY_COPIES, source, MESH], capture_output=True, text=True,
                           check=True, env=dict(os.environ))
        lines = r.stdout.strip().splitlines()
        print("\n".join(lines if source == "numpy" else lines[-1:]))


if __name__ == "__main__":
    main()
