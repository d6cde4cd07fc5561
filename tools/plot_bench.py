#!/usr/bin/env python3
"""Plot `ptvr bench` results: image error (RMSE against the exact reference, log) against
median frame time (log), one panel per scene, one marker per mode, the Pareto front
(no other mode is both faster and more accurate) drawn as a line and its modes ringed.
The reference's own time is a dashed vertical line. In a playback scene (one with
"series") the time is the render loop's per frame (io wait + render, after the first
frame) and the error that of the last frame against the reference of the last step.

    python3 tools/plot_bench.py bench-out/results.json -o bench-out/error_vs_time.png
"""
import argparse
import json
import math
import sys

import matplotlib

matplotlib.use("Agg")  # headless: no display needed
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.ticker import FuncFormatter, LogLocator, NullFormatter  # noqa: E402

# A mode whose RMSE is exactly 0 (the reference against itself) still needs a place on
# a log axis: it is drawn at this floor, which sits below any float32 rounding error.
RMSE_FLOOR = 1e-8


def pareto_front(points):
    """Indices of the points (time, error) not dominated by another: sorted by time, each
    kept point has a smaller error than every faster one."""
    order = sorted(range(len(points)), key=lambda i: (points[i][0], points[i][1]))
    front, best = [], math.inf
    for i in order:
        if points[i][1] < best:
            front.append(i)
            best = points[i][1]
    return front


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("results", help="results.json written by ptvr bench")
    ap.add_argument("-o", "--output", default="error_vs_time.png", help="PNG to write")
    args = ap.parse_args()

    with open(args.results) as f:
        results = json.load(f)
    scenes = [s for s in results["scenes"]]
    if not scenes:
        sys.exit("plot_bench.py: no scenes in " + args.results)

    modes = []  # every mode name, in first-seen order, for one colour and marker each
    for s in scenes:
        for m in s["modes"]:
            plotted = m.get("status") == "ok" and "error" in m and "total" in m
            if plotted and not m.get("is_reference") and m["mode"] not in modes:
                modes.append(m["mode"])
    cmap = plt.get_cmap("tab20")
    markers = "os^vD<>pPX*h"
    style = {name: (cmap(i % 20), markers[i % len(markers)]) for i, name in enumerate(modes)}

    cols = min(3, len(scenes))
    rows = (len(scenes) + cols - 1) // cols
    fig, axes = plt.subplots(rows, cols, figsize=(5.2 * cols, 4.2 * rows), squeeze=False)
    for ax in axes.flat[len(scenes):]:
        ax.set_visible(False)

    for ax, s in zip(axes.flat, scenes):
        pts, names = [], []
        for m in s["modes"]:
            if m.get("is_reference") or m["status"] != "ok" or "error" not in m or "total" not in m:
                continue
            pts.append((m["total"]["median_ms"], max(m["error"]["rmse"], RMSE_FLOOR)))
            names.append(m["mode"])
        for (t, e), name in zip(pts, names):
            colour, marker = style[name]
            ax.scatter([t], [e], color=colour, marker=marker, s=40, zorder=3)
            if e <= RMSE_FLOOR:
                ax.annotate("rmse 0", (t, e), textcoords="offset points", xytext=(6, 4), fontsize=7)
        if pts:
            front = pareto_front(pts)
            fx = [pts[i][0] for i in front]
            fy = [pts[i][1] for i in front]
            ax.step(fx, fy, where="post", color="black", lw=1, zorder=2, label="Pareto front")
            ax.scatter(fx, fy, s=140, facecolors="none", edgecolors="black", zorder=4)
        ref_ms = s["reference"]["ms"]
        if ref_ms > 0:
            ax.axvline(ref_ms, color="grey", ls="--", lw=1)
            ax.text(ref_ms, 0.98, " reference", transform=ax.get_xaxis_transform(),
                    rotation=90, va="top", ha="right", fontsize=7, color="grey")
        ax.set_xscale("log")
        ax.set_yscale("log")
        # Span at least a factor 4 on each axis so that a few labelled ticks show; label
        # times as plain numbers and hide minor labels (they overlap on narrow ranges).
        xs = [p[0] for p in pts] + ([ref_ms] if ref_ms > 0 else [])
        ys = [p[1] for p in pts]
        for values, setter in ((xs, ax.set_xlim), (ys, ax.set_ylim)):
            if values:
                lo, hi = min(values), max(values)
                pad = max(2.0, math.sqrt(4.0 * lo / hi))
                setter(lo / pad, hi * pad)
        ax.xaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
        ax.xaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:g}"))
        ax.xaxis.set_minor_formatter(NullFormatter())
        if ys and max(ys) / min(ys) < 10:  # no decade inside the range: label 1, 2, 5 too
            ax.yaxis.set_major_locator(LogLocator(base=10, subs=(1.0, 2.0, 5.0)))
            ax.yaxis.set_major_formatter(FuncFormatter(lambda v, _: f"{v:.2g}"))
        ax.yaxis.set_minor_formatter(NullFormatter())
        ax.set_xlabel("median frame time (ms)")
        ax.set_ylabel("RMSE vs reference (premultiplied RGBA)")
        w, h = s["size"]
        title = f'{s["name"]}: {s["cells"]:,} tets, {w}x{h}'
        if "series" in s:  # a playback scene: time = the render loop per frame
            title += f', playback of {s.get("series_steps", "?")} steps'
        ax.set_title(title, fontsize=10)
        ax.grid(True, which="both", alpha=0.3)

    handles = [plt.Line2D([], [], color=style[n][0], marker=style[n][1], ls="", label=n) for n in modes]
    handles.append(plt.Line2D([], [], color="black", lw=1, marker="o", mfc="none", label="Pareto front"))
    fig.legend(handles=handles, loc="lower center", ncol=min(4, len(handles)), fontsize=7,
               frameon=False)
    legend_rows = (len(handles) + 3) // 4
    fig.tight_layout(rect=(0, 0.03 * legend_rows + 0.02, 1, 1))
    fig.savefig(args.output, dpi=110)
    print("plot_bench.py: wrote " + args.output)


if __name__ == "__main__":
    main()
