#!/usr/bin/env bash
# The bricks' scaling curve (issue #18): for each Kuhn grid size N (ptvr_make_grid N:
# 6·N³ tets), `ptvr bench --timing-only` of the default mode at 512², once with the mesh
# whole and once in bricks of --brick-cells (default 2,000,000), each in its own process
# under /usr/bin/time -v for the peak host memory. Prints one row per run: tets, bricks,
# median warm frame, first frame, ns per tet, peak RSS, GPU bytes the renderer reported.
#   tools/bricks-scaling.sh [-b BUILD] [-c BRICK_CELLS] [-m MODES] [N ...]   (default N: 55 94 119 161)
# Grids are written once to ${PTVR_SCALING_DIR:-/tmp/ptvr-scaling}/kuhnN.vtu.
set -euo pipefail
build=build/release cells=2000000 modes=default
while getopts "b:c:m:" o; do
  case $o in b) build=$OPTARG ;; c) cells=$OPTARG ;; m) modes=$OPTARG ;; *) exit 2 ;; esac
done
shift $((OPTIND - 1))
sizes=("$@")
[ ${#sizes[@]} -gt 0 ] || sizes=(55 94 119 161)
dir=${PTVR_SCALING_DIR:-/tmp/ptvr-scaling}
mkdir -p "$dir"
command -v /usr/bin/time >/dev/null || { echo "bricks-scaling: needs /usr/bin/time (apt-get install time)" >&2; exit 1; }

printf "%-10s %-7s %7s %12s %12s %10s %10s %12s\n" tets layout bricks "frame ms" "first ms" "ns/tet" "peak MiB" "gpu MiB"
for n in "${sizes[@]}"; do
  mesh=$dir/kuhn$n.vtu
  [ -s "$mesh" ] || "$build/ptvr_make_grid" "$n" "$mesh" >/dev/null
  for layout in whole bricks; do
    extra=""
    [ "$layout" = bricks ] && extra=", \"brick_cells\": $cells"
    scene=$dir/scene-$n-$layout.json
    printf '[{"name": "%s", "mesh": "%s", "array": "field", "azimuth": 30, "elevation": 25, "size": [512, 512]%s}]\n' \
      "$layout" "$mesh" "$extra" > "$scene"
    out=$dir/out-$n-$layout
    /usr/bin/time -v "$build/ptvr" bench "$scene" --modes "$modes" --timing-only --frames 3 -o "$out" --no-plot \
      > "$out.log" 2> "$out.time" || { echo "bricks-scaling: N=$n $layout failed (see $out.log, $out.time)" >&2; continue; }
    peak=$(awk -F: '/Maximum resident set size/ {print int($2 / 1024)}' "$out.time")
    python3 - "$out/results.csv" "$layout" "$peak" <<'PY'
import csv, sys
rows = [r for r in csv.DictReader(open(sys.argv[1])) if r["status"] == "ok"]
for r in rows:
    tets = float(r["cells"]); ms = float(r["total_median_ms"])
    bricks = r.get("bricks") or "1"
    gpu = float(r["gpu_bytes"]) / 2**20 if r.get("gpu_bytes") else 0.0
    print(f"{int(tets):<10d} {sys.argv[2]:<7s} {int(float(bricks)):>7d} {ms:>12.1f} {float(r['warmup_ms']):>12.1f} "
          f"{ms * 1e6 / tets:>10.1f} {sys.argv[3]:>10s} {gpu:>12.1f}  {r['mode']}")
PY
  done
done
