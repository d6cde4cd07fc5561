#!/usr/bin/env python3
"""Plots docs/mpi-scaling.png: the MPI runs measured on the 2-core machine
(tools/mpi-scaling.sh, 2026-12-23) and the compositing model of docs/mpi-scaling.md,
extrapolated to 1024 ranks. Usage: python3 docs/mpi_scaling_plot.py [out.png]"""
import math
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

# tools/mpi-scaling.sh weak / strong: ranks -> (frame, load, render, composite) ms
WEAK = {1: (956, 35, 907, 13.4), 2: (947, 28, 890, 13.1), 3: (1438, 43, 1361, 18.0),
        4: (1711, 64, 1571, 23.9), 6: (2221, 90, 2044, 22.9), 8: (2768, 120, 2551, 25.1)}
STRONG = {1: (11963, 246, 11416, 9.6), 2: (6831, 314, 6130, 15.5), 4: (6811, 359, 6089, 22.0),
          8: (7794, 428, 6907, 38.8)}
# tools/mpi-scaling.sh redistribute (a .pvtu of N pieces, ~1M tets per rank): ranks ->
# (read, clip, exchange) ms of the slowest rank, cells added by clipping and cells moved
# (fractions of the mesh), MiB sent (all ranks)
REDIST = {"slabs-z": {1: (162, 0, 56, 0, 0, 0), 2: (240, 81, 95, .053, .527, 18.8), 3: (334, 191, 186, .078, .719, 38.8),
                      4: (415, 259, 173, .084, .813, 58.7), 6: (626, 535, 297, .100, .913, 100.6),
                      8: (818, 796, 363, .084, .944, 138.6)},
          "roundrobin": {2: (291, 71, 131, .053, .531, 21.8), 4: (804, 331, 392, .084, .813, 84.9),
                         8: (3227, 1627, 1834, .084, .948, 276.2)}}
TETS = {1: 998250, 2: 1971054, 3: 2958234, 4: 3951018, 6: 6000000, 8: 7986000}
CORES = 2
PIXELS = 512 * 512
BYTES_PER_PIXEL = 16  # float RGBA


def fit_composite():
    """Least squares of composite ms = c0 + c1 * log2(N) over every run with N > 1."""
    pts = [(math.log2(n), v[3]) for d in (WEAK, STRONG) for n, v in d.items() if n > 1]
    mx = sum(x for x, _ in pts) / len(pts)
    my = sum(y for _, y in pts) / len(pts)
    c1 = sum((x - mx) * (y - my) for x, y in pts) / sum((x - mx) ** 2 for x, _ in pts)
    return my - c1 * mx, c1


def model_bytes(n, strategy):
    """Bytes a rank sends to composite one image of PIXELS on n ranks (docs/mpi-scaling.md)."""
    image = PIXELS * BYTES_PER_PIXEL
    if n == 1:
        return 0.0
    if strategy in ("bswap", "radixk"):  # reduce-scatter, then the pieces gathered on rank 0
        return image * (1 - 1 / n) + image / n
    if strategy == "tree":  # whole images up a binary tree: the busiest rank sends log2 n
        return image * math.log2(n)
    raise ValueError(strategy)


def redistribution_bytes(n, cells, clip, vertices_per_cell):
    """Bytes all ranks send: the moved cells (1 - 1/N of them for pieces unrelated to the
    boxes), after clipping, 16 bytes a cell and 16 a vertex (12 + 4 for one array)."""
    return 16 * (1 - 1 / n) * cells * (1 + clip) * (1 + vertices_per_cell)


def main():
    out = sys.argv[1] if len(sys.argv) > 1 else "docs/mpi-scaling.png"
    c0, c1 = fit_composite()
    fig, axes = plt.subplots(1, 4, figsize=(20, 4.2))
    ax = axes[0]
    ns = sorted(WEAK)
    ax.plot(ns, [WEAK[n][0] for n in ns], "o-", label="weak: frame (1M tets per rank)")
    ax.plot(ns, [WEAK[n][2] for n in ns], "s--", label="weak: slowest render")
    ax.plot(ns, [WEAK[1][2] * max(1, n / CORES) for n in ns], ":", label=f"model: render x max(1, N/{CORES} cores)")
    ax.set_xlabel("ranks N")
    ax.set_ylabel("ms")
    ax.set_title("weak scaling, 512², this 2-core machine")
    ax.legend(fontsize=8)
    ax = axes[1]
    ns = sorted(STRONG)
    ax.plot(ns, [STRONG[n][0] for n in ns], "o-", label="strong: frame (48M tets)")
    ax.plot(ns, [STRONG[1][2] / min(n, CORES) for n in ns], ":", label="model: render / min(N, cores)")
    ax.set_xscale("log", base=2)
    ax.set_xlabel("ranks N")
    ax.set_ylabel("ms")
    ax.set_title("strong scaling, 48M tets")
    ax.legend(fontsize=8)
    ax = axes[2]
    big = [2 ** k for k in range(0, 11)]
    ax.plot(big, [c0 + c1 * math.log2(n) for n in big], "-", label=f"composite ms = {c0:.1f} + {c1:.1f} log2 N (fit)")
    meas = sorted({n: v[3] for d in (WEAK, STRONG) for n, v in d.items()}.items())
    ax.plot([n for n, _ in meas], [v for _, v in meas], "o", label="measured")
    ax2 = ax.twinx()
    for s, style, color in (("bswap", "--", "tab:gray"), ("tree", "-.", "tab:red")):
        ax2.plot(big, [model_bytes(n, s) / 2**20 for n in big], style, color=color, label=f"{s}: MiB sent, busiest rank")
    ax.set_xscale("log", base=2)
    ax.set_xlabel("ranks N")
    ax.set_ylabel("composite ms (shared memory)")
    ax2.set_ylabel("MiB sent per frame")
    ax.set_title("IceT compositing, 512² float RGBA")
    ax.legend(fontsize=8, loc="upper left")
    ax2.legend(fontsize=8, loc="lower right")
    ax = axes[3]
    for split, mark, v in (("slabs-z", "o", lambda n: 0.2), ("roundrobin", "s", lambda n: n / 6)):
        d = REDIST[split]
        ns = sorted(d)
        ax.plot(ns, [d[n][5] for n in ns], mark, label=f"{split}: MiB sent (measured)")
        ax.plot(ns, [redistribution_bytes(n, TETS[n], d[n][3], v(n)) / 2**20 for n in ns], "--",
                label=f"{split}: model, {'0.2' if split == 'slabs-z' else 'N/6'} vertices per cell")
    ax.set_xlabel("ranks N")
    ax.set_ylabel("MiB sent, all ranks")
    ax.set_title(".pvtu redistribution, ~1M tets per rank")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(out, dpi=110)
    print(f"wrote {out}; composite fit c0 {c0:.2f} ms, c1 {c1:.2f} ms per doubling")


if __name__ == "__main__":
    main()
