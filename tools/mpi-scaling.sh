#!/usr/bin/env bash
# MPI scaling of `mpirun -np N ptvr render` (issue #19) on this machine, 512², raycast
# (the default here), each grid drawn from its brick cache (ranks read only their bricks):
#   weak:   N ranks on a Kuhn grid of about N × CELLS tets (ptvr_make_grid n, 6·n³ tets)
#   strong: N ranks on one grid (-s n, default 200: 48M tets)
# One run per row; OMP_NUM_THREADS = cores / N (at least 1), so N > cores oversubscribes.
# Prints per row: ranks, tets, the frame (rank 0's whole render call), the slowest rank's
# load and render, IceT's composite (rank 0's call) and its share of render + composite, peak RSS
# summed over the ranks is not measured (see bench/README.md for one process's). A row's
# first run writes its cache (rank 0; not in the frame: the frame is the render call).
#   tools/mpi-scaling.sh [-b BUILD] [-c CELLS_PER_RANK] [-s STRONG_N] [-r "1 2 4 8"] [weak|strong]...
set -euo pipefail
build=build/release cells=1000000 strong=200 ranks="1 2 3 4 6 8"
while getopts "b:c:s:r:" o; do
  case $o in b) build=$OPTARG ;; c) cells=$OPTARG ;; s) strong=$OPTARG ;; r) ranks=$OPTARG ;; *) exit 2 ;; esac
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
printf "%-7s %5s %10s %10s %10s %10s %10s %8s\n" kind ranks tets "frame ms" "load ms" "render ms" "comp. ms" share
for kind in "${kinds[@]}"; do
  for np in $ranks; do
    if [ "$kind" = weak ]; then
      n=$(python3 -c "print(round(($np * $cells / 6) ** (1 / 3)))")
    else
      n=$strong
    fi
    row "$kind" "$np" "$n"
  done
done
