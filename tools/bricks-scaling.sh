#!/usr/bin/env bash
# The bricks' scaling curve (issue #18): for each Kuhn grid size N (ptvr_make_grid N:
# 6·N³ tets), `ptvr bench --timing-only` of the default mode at 512², once with the mesh
# whole and once in bricks of --brick-cells (default 2,000,000), each in its own process
# under /usr/bin/time -v for the peak host memory. Prints one row per run: tets, bricks,
# median warm frame, first frame, ns per tet, peak RSS, GPU bytes the renderer reported.
# With -g SIZE, a third layout: the mesh drawn from its brick cache (docs/brick-cache.md)
# under --gpu-memory SIZE, which streams what does not fit: `ptvr convert --bricks` once
# (its time and peak memory on a row of its own), then `ptvr render --brick-cache` three
# times, each a process of its own (every frame is a first frame: the streamed bricks are
# read and prepared anew every frame anyway); the median frame, the first (slowest) one,
# and the largest peak.
#   tools/bricks-scaling.sh [-b BUILD] [-c BRICK_CELLS] [-m MODES] [-g SIZE] [-w] [N ...]
#   (default N: 55 94 119 161; -w: the cache layout alone, no whole/bricks bench runs)
# Grids are written once to ${PTVR_SCALING_DIR:-/tmp/ptvr-scaling}/kuhnN.vtu.
set -euo pipefail
build=build/release cells=2000000 modes=default gpu="" layouts="whole bricks"
while getopts "b:c:m:g:w" o; do
  case $o in
    b) build=$OPTARG ;; c) cells=$OPTARG ;; m) modes=$OPTARG ;; g) gpu=$OPTARG ;; w) layouts="" ;; *) exit 2 ;;
  esac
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
  for layout in $layouts; do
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
  [ -n "$gpu" ] || continue
  # The brick cache: converted once, then rendered from in three processes.
  cache=$dir/kuhn$n.bricks out=$dir/out-$n-cache
  mkdir -p "$out"
  /usr/bin/time -v "$build/ptvr" convert "$mesh" --bricks "$cache" --gpu-memory "$gpu" > "$out/convert.log" 2>&1 ||
    { echo "bricks-scaling: N=$n convert failed (see $out/convert.log)" >&2; continue; }
  cpeak=$(awk -F: '/Maximum resident set size/ {print int($2 / 1024)}' "$out/convert.log")
  cwall=$(awk '/Elapsed \(wall clock\)/ {print $NF}' "$out/convert.log")
  printf "%-10s %-7s %7s %12s %12s %10s %10s %12s  %s\n" "$((6 * n * n * n))" convert - - - - "$cpeak" - \
    "ptvr convert --bricks --gpu-memory $gpu: $cwall wall"
  for run in 1 2 3; do
    /usr/bin/time -v "$build/ptvr" render "$mesh" --brick-cache "$cache" --array field --azimuth 30 --elevation 25 \
      --size 512,512 --stats -o "$out/frame.exr" > "$out/render-$run.log" 2>&1 ||
      { echo "bricks-scaling: N=$n render from the cache failed (see $out/render-$run.log)" >&2; continue 2; }
  done
  python3 - "$out" "$n" <<'PY'
import re, statistics, sys
out, n = sys.argv[1], int(sys.argv[2])
frames, peaks, bricks = [], [], "?"
for run in (1, 2, 3):
    text = open(f"{out}/render-{run}.log").read()
    frames.append(float(re.search(r"\n  frame +([0-9.]+) ms", text).group(1)))
    peaks.append(int(re.search(r"Maximum resident set size \(kbytes\): (\d+)", text).group(1)) // 1024)
    bricks = re.search(r"\n  bricks: (\d+)", text).group(1)
tets = 6 * n ** 3
ms = statistics.median(frames)
print(f"{tets:<10d} {'cache':<7s} {int(bricks):>7d} {ms:>12.1f} {max(frames):>12.1f} {ms * 1e6 / tets:>10.1f} "
      f"{max(peaks):>10d} {'-':>12s}  render --brick-cache (3 processes)")
PY
done
