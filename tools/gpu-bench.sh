#!/usr/bin/env bash
# The GPU bench (issue #17): frames per second and tetrahedra per second, sort included,
# for every renderer and mode on Kuhn-split grids of 1M, 10M and 50M tetrahedra, on
# whatever GL device the headless backend finds. Nothing depends on it.
#
#   bash tools/gpu-bench.sh [--sizes 1M,10M,50M] [--frames 4] [--size 512]
#                           [--modes GLOBS] [--backend egl] [--grids DIR] [-o DIR]
#
# Every frame turns the view by 5° (the bench's "orbit"), so every frame sorts again and
# the times are whole frames: cull, sort, projection, draw and readback (the mesh upload
# falls in the warm-up frame, reported apart). No reference is rendered
# (`ptvr bench --timing-only`): the CPU reference of a 50M-tet grid would take hours; the
# error of each mode is what `ptvr bench bench/targets.json` measures. A grid whose
# estimated host memory exceeds MemAvailable is skipped with a message; one that does not
# fit the GL device's buffers shows the renderer's error in its row.
#
# Sizes take a k or M suffix; each becomes the grid n³ cubes × 6 tets nearest to it
# (1M: 55³, 998,250 tets; 10M: 119³, 10,110,954; 50M: 203³, 50,192,562), made once by
# ptvr_make_grid under --grids (default /tmp/ptvr-gpu-bench). The default modes are every
# sorting renderer's modes with the default sorter (radix) and culling on (the default
# transfer function culls nothing on these grids, and the sorters are compared by `ptvr
# bench`), and raycast's on each device (cpu, and gpu: its GL compute walk).
set -euo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
build="${PTVR_BUILD:-$here/build/release}"
sizes="1M,10M,50M"
frames=4
size=512
modes='*/radix/*cull=on*,raycast/device=cpu/*,raycast/device=gpu/*'
backend=egl
grids=/tmp/ptvr-gpu-bench
out=""
# Host bytes per tetrahedron while a grid is read and rendered: the memory check's
# estimate (`ptvr bench` peaked at 803 MiB on the 998,250-tet grid here, its reference
# included, 2026-12).
bytesPerTet=${PTVR_GPU_BENCH_BYTES_PER_TET:-850}

usage() { sed -n '2,21p' "$0" | sed 's/^# \{0,1\}//'; exit "${1:-0}"; }
while [ $# -gt 0 ]; do
  case "$1" in
    --sizes) sizes="$2"; shift 2 ;;
    --frames) frames="$2"; shift 2 ;;
    --size) size="$2"; shift 2 ;;
    --modes) modes="$2"; shift 2 ;;
    --backend) backend="$2"; shift 2 ;;
    --grids) grids="$2"; shift 2 ;;
    -o) out="$2"; shift 2 ;;
    -h|--help) usage ;;
    *) echo "gpu-bench: unknown option '$1'" >&2; usage 2 >&2 ;;
  esac
done
for tool in ptvr ptvr_make_grid; do
  [ -x "$build/$tool" ] || { echo "gpu-bench: $build/$tool not found: build first (bash tools/build.sh release)" >&2; exit 1; }
done
mkdir -p "$grids"
out="${out:-$grids/out}"
mkdir -p "$out"

# "50M" -> 50000000; the cube count n with 6n³ nearest to it
tets_of() {
  local s="$1"
  case "$s" in
    *[kK]) echo $(( ${s%?} * 1000 )) ;;
    *M) echo $(( ${s%?} * 1000000 )) ;;
    *[!0-9]*|"") echo "gpu-bench: --sizes: '$s' is not a count (e.g. 1M, 250k, 5000)" >&2; exit 2 ;;
    *) echo "$s" ;;
  esac
}
cubes_of() { python3 -c "import sys; t=int(sys.argv[1]); print(max(1, round((t / 6) ** (1 / 3))))" "$1"; }

available_kib=$(awk '/MemAvailable/ {print $2}' /proc/meminfo)
scenes="$out/scenes.json"
entries=""
IFS=',' read -ra list <<< "$sizes"
for s in "${list[@]}"; do
  wanted=$(tets_of "$s")
  n=$(cubes_of "$wanted")
  tets=$(( 6 * n * n * n ))
  need_kib=$(( tets / 1024 * bytesPerTet ))
  if [ "$need_kib" -gt "$available_kib" ]; then
    echo "gpu-bench: skipping $s ($n³ grid, $tets tets): needs about $(( need_kib / 1048576 )) GiB of host memory, $(( available_kib / 1048576 )) GiB available"
    continue
  fi
  grid="$grids/kuhn$n.vtu"
  if [ ! -s "$grid" ]; then
    echo "gpu-bench: making $grid ($tets tets)"
    "$build/ptvr_make_grid" "$n" "$grid.part" >/dev/null
    mv "$grid.part" "$grid"
  fi
  [ -n "$entries" ] && entries+=","
  entries+="
    {\"name\": \"kuhn$n\", \"mesh\": \"$grid\", \"array\": \"field\", \"azimuth\": 30, \"elevation\": 25, \"orbit\": 5}"
done
[ -n "$entries" ] || { echo "gpu-bench: no grid fits; nothing to run" >&2; exit 1; }
cat > "$scenes" <<EOF
{
  "defaults": {"size": [$size, $size], "tf": "default"},
  "scenes": [$entries
  ]
}
EOF

"$build/ptvr" bench "$scenes" --timing-only --no-plot --frames "$frames" --backend "$backend" \
  --modes "$modes" -o "$out" >"$out/bench.log" 2>&1 || { cat "$out/bench.log" >&2; exit 1; }

# The table: whole frames (median of the timed frames) as frames/s and tets/s.
python3 - "$out/results.json" "$out/results.csv" <<'EOF'
import csv, json, sys
report = json.load(open(sys.argv[1]))
device = ""
for scene in report.get("scenes", []):
    for mode in scene.get("modes", []):
        for note in mode.get("notes", []):
            if note.startswith("gl device: "):
                device = note[len("gl device: "):]
print("GL device:", device or "(not reported)")
print(f"{'grid':<10} {'tets':>11} {'mode':<62} {'frame ms':>9} {'sort ms':>8} {'frames/s':>9} {'Mtets/s':>8}")
refused = {}
for row in csv.DictReader(open(sys.argv[2])):
    if row["status"] != "ok":  # a combination the renderer refuses, or an error (memory)
        refused.setdefault(row["status"].splitlines()[0], []).append(f"{row['scene']} {row['mode']}")
        continue
    ms = float(row["total_median_ms"])
    sort = row.get("sort_median_ms") or "0"
    cells = int(row["cells"])
    print(f"{row['scene']:<10} {cells:>11,} {row['mode']:<62} {ms:>9.1f} {float(sort):>8.1f} "
          f"{1e3 / ms:>9.2f} {cells / ms / 1e3:>8.2f}")
for status, rows in refused.items():
    print(f"not run ({len(rows)}): {status}")
    for r in rows[:3]:
        print(f"    {r}")
    if len(rows) > 3:
        print(f"    ... and {len(rows) - 3} more")
EOF
echo "gpu-bench: scenes $scenes, results $out/results.csv, log $out/bench.log"
