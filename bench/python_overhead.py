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


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--warm", type=int, default=5)
    args = ap.parse_args()
    if not os.path.exists(MESH):
        subprocess.run([os.path.join(ROOT, "build", "release", "ptvr_make_grid"), "55", MESH], check=True)

    # 1. cold frames, alternated
    cli, py, py_inner = [], [], []
    for _ in range(args.runs):
        cli.append(cli_cold())
        p = python_cold()
        py.append(p["wall"])
        py_inner.append(p["frame"])
    c, p, pi = statistics.median(cli), statistics.median(py), statistics.median(py_inner)
    print(f"cold frame, median of {args.runs} (s): CLI {c:.3f}   Python render() {p:.3f}   "
          f"(its frame call {pi:.3f})   Python/CLI = {p / c:.3f}")
    print("  CLI runs:", " ".join(f"{x:.3f}" for x in cli))
    print("  Python runs:", " ".join(f"{x:.3f}" for x in py))

    # 2. warm frames: new azimuth every frame, so each one sorts again
    import ptvr
    mesh = ptvr.read(MESH, array="field")
    ptvr.render(mesh, **KW)
    walls, inner = [], []
    for k in range(args.warm):
        t0 = time.perf_counter()
        _, stats = ptvr.render(mesh, stats=True, **dict(KW, azimuth=30 + k + 1))
        walls.append(time.perf_counter() - t0)
        inner.append(stats["frame_seconds"])
    w, i = statistics.median(walls), statistics.median(inner)
    over = statistics.median([a - b for a, b in zip(walls, inner)])
    print(f"warm frame, median of {args.warm} (s): render() {w:.4f}   frame call {i:.4f}   "
          f"Python's own part {over * 1e3:.2f} ms ({over / i * 100:.2f}%)")
    del mesh

    # 3. copies of a NumPy mesh
    import numpy as np
    import gc
    gc.collect()
    src = ptvr.read(MESH, array="field")
    points = np.ascontiguousarray(src.points.astype(np.float32))
    tets = np.ascontiguousarray(src.tets.astype(np.int32))
    scalars = np.ascontiguousarray(src.scalars("field"))
    del src
    gc.collect()
    mib = 1 / (1024.0 * 1024.0)
    sizes = {"points": points.nbytes * mib, "tets": tets.nbytes * mib, "scalars": scalars.nbytes * mib}
    total = sum(sizes.values())
    r0 = rss()
    mesh = ptvr.Mesh(points, tets, {"field": scalars})
    r1 = rss()
    ptvr.render(mesh, **KW)
    r2 = rss()
    print(f"NumPy arrays: {total:.1f} MiB (" + ", ".join(f"{k} {v:.1f}" for k, v in sizes.items()) + ")")
    print(f"ptvr.Mesh(...): resident +{r1['VmRSS'] - r0['VmRSS']:.1f} MiB "
          f"(the mesh's own copy: positions {len(points) * 12 * mib:.1f} + cells {len(tets) * 16 * mib:.1f} + "
          f"scalars {len(scalars) * 4 * mib:.1f} = {(len(points) * 16 + len(tets) * 16) * mib:.1f} MiB)")
    print(f"first render: resident +{r2['VmRSS'] - r1['VmRSS']:.1f} MiB, peak {r2['VmHWM']:.1f} MiB "
          f"(on llvmpipe the GL buffers are host memory: the upload itself)")


if __name__ == "__main__":
    main()
