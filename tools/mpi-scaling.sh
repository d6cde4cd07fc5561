#!/usr/bin/env bash
# MPI scaling of `mpirun -np N ptvr render` (issue #19) on this machine, 512², raycast
# (the default here), each grid drawn from its brick cache (ranks read only their bricks):
#   weak:   N ranks on a Kuhn grid of about N × CELLS tets (ptvr_make_grid n, 6·n³ tets)
#   strong: N ranks on one grid (-s n, default 200: 48M tets)
#   redistribute: N ranks on the weak grids cut into a .pvtu of N pieces (tools/make-pvtu.py,
#           decomposition -p slabs-z|index|roundrobin, default slabs-z), redistributed
#           into one k-d box per rank (mpi/Redistribute.h); adds each phase of the load
#           (the slowest rank's read, clip, exchange), the cells clipping added and the
#           cells moved (% of the mesh's), and the bytes sent (all ranks' sum)
# One run per row; OMP_NUM_THREADS = cores / N (at least 1), so N > cores oversubscribes.
# Prints per row: ranks, tets, the frame (rank 0's whole render call), the slowest rank's
# load and render, IceT's composite (rank 0's call) and its share of render + composite, peak RSS
# summed over the ranks is not measured (see bench/README.md for one process's). A row's
# first run writes its cache (rank 0; not in the frame: the frame is the render call).
#   tools/mpi-scaling.sh [-b BUILD] [-c CELLS_PER_RANK] [-s STRONG_N] [-r "1 2 4 8"] [-p SPLIT]
#                        [weak|strong|redistribute]...
set -euo pipefail
build=build/release cells=1000000 strong=200 ranks="1 2 3 4 6 8" split=slabs-z
while getopts "b:c:s:r:p:" o; do
  case $o in
    b) build=$OPTARG ;; c) cells=$OPTARG ;; s) strong=$OPTARG ;; r) ranks=$OPTARG ;; p) split=$OPTARG ;; *) exit 2 ;;
  esac
done
shift $((OPTIND - 1))
kinds=("$@")
[ ${#kinds[@]} -gt 0 ] || kinds=(weak strong)
dir=${PTVR_SCALING_DIR:-/tmp/ptvr-scaling}
mkdir -p "$dir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
cores=$(nproc)
grid() {  # grid <n>: the grid and its cache (bricks of a quarter of the smallest share)
  local n=$1 mesh=$dir/kuhn$1.vtu
  [ -s "$mesh" ] || "$build/ptvr_make_grid" "$n" "$mesh" >/dev/null
  echo "$mesh"
}
row() {  # row <kind> <ranks> <n>
  local kind=$1 np=$2 n=$3 mesh
  mesh=$(grid "$n")
  local tets=$((6 * n * n * n)) threads=$((cores / np))
  ((threads >= 1)) || threads=1
  # Weak: bricks of a quarter of a rank's share (a cache per N); strong: 32 bricks for
  # every N (one cache, written by the first row).
  local bcells=$((tets / (4 * np))) cache=$dir/kuhn$n-mpi$np.bricks
  if [ "$kind" = strong ]; then bcells=$((tets / 32)) cache=$dir/kuhn$n-mpi-strong.bricks; fi
  local log=$dir/mpi-$kind-$np-$n.log
  for pass in cache frame; do  # the first pass writes the cache when it is not there yet
  OMP_NUM_THREADS=$threads mpirun --oversubscribe --bind-to none -np "$np" "$build/ptvr" render "$mesh" \
    --brick-cache "$cache" --brick-cells "$bcells" --array field --azimuth 30 --elevation 25 \
    --size 512,512 --stats -o "$dir/mpi-$kind-$np.exr" >"$log" 2>&1 ||
    { echo "mpi-scaling: $kind N=$np failed (see $log)" >&2; return; }
  done
  python3 - "$log" "$kind" "$np" "$tets" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
frame = float(re.search(r"\n  frame +([0-9.]+) ms", text).group(1))
loads = [float(x) for x in re.findall(r"rank \d+: .* load ([0-9.]+) ms", text)]
renders = [float(x) for x in re.findall(r"rank \d+: .* render ([0-9.]+) ms", text)]
comp = float(re.search(r"\n  composite +([0-9.]+) ms \(IceT", text).group(1))
# The composite's share of the drawing: the slowest rank's render plus the composite.
print(f"{sys.argv[2]:<7s} {int(sys.argv[3]):>5d} {int(sys.argv[4]):>10d} {frame:>10.0f} {max(loads):>10.0f} "
      f"{max(renders):>10.0f} {comp:>10.1f} {100 * comp / (max(renders) + comp):>7.1f}%")
PY
}
redistribute_row() {  # redistribute_row <ranks> <n>
  local np=$1 n=$2 mesh
  mesh=$(grid "$n")
  local tets=$((6 * n * n * n)) threads=$((cores / np)) pvtu=$dir/pv/kuhn$n-$split-$np.pvtu
  ((threads >= 1)) || threads=1
  [ -s "$pvtu" ] || /usr/bin/python3 "$(dirname "$0")/make-pvtu.py" "$mesh" "$pvtu" --pieces "$np" --split "$split" >/dev/null
  local log=$dir/mpi-redistribute-$split-$np-$n.log
  OMP_NUM_THREADS=$threads mpirun --oversubscribe --bind-to none -np "$np" "$build/ptvr" render "$pvtu" \
    --array field --azimuth 30 --elevation 25 --size 512,512 --stats -o "$dir/mpi-redistribute-$np.exr" >"$log" 2>&1 ||
    { echo "mpi-scaling: redistribute N=$np failed (see $log)" >&2; return; }
  python3 - "$log" "$np" "$tets" <<'PY'
import re, sys
text = open(sys.argv[1]).read()
rows = re.findall(r"rank \d+: .* load ([0-9.]+) ms \(read ([0-9.]+) ms, clip ([0-9.]+) ms, exchange ([0-9.]+) ms; "
                  r"cells read \d+, clipped (\d+), sent (\d+) with \d+ vertices, (\d+) bytes\), render ([0-9.]+) ms", text)
col = lambda k: [float(r[k]) for r in rows]
frame = float(re.search(r"\n  frame +([0-9.]+) ms", text).group(1))
comp = float(re.search(r"\n  composite +([0-9.]+) ms \(IceT", text).group(1))
tets = int(sys.argv[3])
print(f"redist. {int(sys.argv[2]):>5d} {tets:>10d} {frame:>10.0f} {max(col(0)):>10.0f} {max(col(1)):>8.0f} "
      f"{max(col(2)):>8.0f} {max(col(3)):>8.0f} {100 * (sum(col(4)) / tets - 1):>7.1f}% {100 * sum(col(5)) / tets:>6.1f}% "
      f"{sum(col(6)) / 2**20:>10.1f} {max(col(7)):>10.0f} {comp:>10.1f}")
PY
}
for kind in "${kinds[@]}"; do
  [ "$kind" = redistribute ] || continue
  printf "%-7s %5s %10s %10s %10s %8s %8s %8s %8s %7s %10s %10s %10s\n" kind ranks tets "frame ms" "load ms" "read ms" \
    "clip ms" "exch. ms" "+clip" "moved" "sent MiB" "render ms" "comp. ms"
  for np in $ranks; do
    redistribute_row "$np" "$(python3 -c "print(round(($np * $cells / 6) ** (1 / 3)))")"
  done
done
header=0
for kind in "${kinds[@]}"; do
  [ "$kind" != redistribute ] || continue
  ((header)) || printf "%-7s %5s %10s %10s %10s %10s %10s %8s\n" kind ranks tets "frame ms" "load ms" "render ms" \
    "comp. ms" share
  header=1
  for np in $ranks; do
    if [ "$kind" = weak ]; then
      n=$(python3 -c "print(round(($np * $cells / 6) ** (1 / 3)))")
    else
      n=$strong
    fi
    row "$kind" "$np" "$n"
  done
done
