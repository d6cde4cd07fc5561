#!/usr/bin/env bash
# Frame times while a transfer-function point is dragged in `ptvr view` (issue 21): a
# script adds an opacity point, drags it through 12 frames (`set moving on`: the
# interactive scale, tables may lag), then moves it 4 times at full scale (tables rebuilt
# in the frame), and the viewer's --stats lines are summarised: render time and the
# "preint table" phase, median over each kind of frame, and how many drag frames drew
# with pending tables. Needs a display (run under xvfb-run -a without one).
# Usage: tools/tf_drag_frames.sh [MESH ARGS...]   (default: Oxygen Post, Momentum)
set -euo pipefail
cd "$(dirname "$0")/.."
ptvr=build/release/ptvr
post=../shared/meshes-src/oxygen-post
if [ $# -eq 0 ]; then set -- "$post/postxyz.bin" --q "$post/postq.bin" --array Momentum; fi
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
{
  echo "tf add 0.7 0.5"; echo "wait-frames 1"; echo "set moving on"
  for i in $(seq 1 12); do echo "tf move 1 0.7 0.$((i % 9 + 1))"; done
  echo "set moving off"
  for i in $(seq 1 4); do echo "tf move 1 0.7 0.$((i + 2))"; done
  echo "wait-frames 2"; echo "quit"
} > "$dir/drag.txt"
"$ptvr" view "$@" --integrate preint --size 512,512 --stats --script "$dir/drag.txt" 2> "$dir/log" >/dev/null
python3 - "$dir/log" <<'PY'
import re, statistics, sys
kinds = {"drag (scale 0.50)": [], "full scale": []}
for line in open(sys.argv[1]):
    m = re.match(r"frame (\d+): \S+ \(scale ([\d.]+)\), render ([\d.]+) ms", line)
    if not m or m.group(1) == "1":  # the first frame uploads and builds everything
        continue
    p = re.search(r"preint table ([\d.]+) ms", line)
    kinds["drag (scale 0.50)" if m.group(2) != "1.00" else "full scale"].append(
        (float(m.group(3)), float(p.group(1)) if p else 0.0, "tf tables pending" in line))
for name, v in kinds.items():
    if not v:
        continue
    print(f"{name}: {len(v)} frames, render median {statistics.median(x[0] for x in v):.1f} ms, "
          f"preint table median {statistics.median(x[1] for x in v):.2f} ms "
          f"(max {max(x[1] for x in v):.2f}), pending tables in {sum(x[2] for x in v)}")
PY
