#!/usr/bin/env bash
# mpirun -np N ptvr render (issue #19): the image equals the single-process image in exact
# mode (RMSE <= 1e-5) for N = 1, 2, 3, 4 and 8, with the reference renderer and raycast
# without early termination (a rank cannot know the opacity in front of it), from a view
# outside and from inside the mesh, from the file and from a brick cache; --stats on rank 0
# lists the ranks and the composite; `play` of a series equals it frame by frame; `bench`
# runs its modes across the ranks; a command line that differs across ranks is refused.
#   mpi_render.sh <mpirun> <ptvr> <mesh> <scratch folder>
set -u
mpirun="$1" ptvr="$2" mesh="$3" dir="$4"
rm -rf "$dir" && mkdir -p "$dir"
# CI runs as root; OpenMPI refuses that unless told.
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1
# One thread per rank: the ranks share this machine's cores.
export OMP_NUM_THREADS=1
run=("$mpirun" --oversubscribe --bind-to none)
fail=0
inside="--camera-position -2,-2,0.5 --focal-point 2,2,0.6 --view-angle 80 --clipping-range 0.01,20"
for renderer in "reference" "raycast --max-opacity 1"; do
  for view in outside inside; do
    extra="--azimuth 30 --elevation 20"
    [ "$view" = inside ] && extra="$inside"
    name="${renderer%% *}-$view"
    # shellcheck disable=SC2086
    "$ptvr" render "$mesh" --renderer $renderer --size 96,72 $extra -o "$dir/$name-single.exr" >"$dir/$name-single.log" 2>&1 ||
      { echo "FAIL: single process $name"; cat "$dir/$name-single.log"; fail=1; continue; }
    for n in 1 2 3 4 8; do
      # shellcheck disable=SC2086
      if ! timeout 120 "${run[@]}" -np "$n" "$ptvr" render "$mesh" --renderer $renderer --size 96,72 $extra \
          --stats -o "$dir/$name-$n.exr" >"$dir/$name-$n.log" 2>&1; then
        echo "FAIL: $name on $n ranks"; cat "$dir/$name-$n.log"; fail=1; continue
      fi
      grep -q "^ranks: $n " "$dir/$name-$n.log" || { echo "FAIL: $name on $n ranks: no 'ranks: $n' in --stats"; fail=1; }
      grep -q "composite .* ms (IceT" "$dir/$name-$n.log" || { echo "FAIL: $name on $n ranks: no composite time"; fail=1; }
      "$ptvr" compare "$dir/$name-$n.exr" "$dir/$name-single.exr" --rmse 1e-5 --max-abs 1e-4 \
        --diff "$dir/$name-$n-diff.png" >"$dir/$name-$n-compare.log" 2>&1 ||
        { echo "FAIL: $name on $n ranks differs from one process:"; cat "$dir/$name-$n-compare.log"; fail=1; }
    done
  done
done

# From a brick cache: rank 0 writes it, every rank reads its own bricks.
"$ptvr" render "$mesh" --renderer reference --size 96,72 --brick-cells 2000 -o "$dir/cache-single.exr" >/dev/null 2>&1
if timeout 120 "${run[@]}" -np 3 "$ptvr" render "$mesh" --renderer reference --size 96,72 --brick-cells 2000 \
    --brick-cache "$dir/post.bricks" -o "$dir/cache-3.exr" >"$dir/cache-3.log" 2>&1; then
  "$ptvr" compare "$dir/cache-3.exr" "$dir/cache-single.exr" --rmse 1e-5 >/dev/null 2>&1 ||
    { echo "FAIL: from the brick cache on 3 ranks"; fail=1; }
else
  echo "FAIL: from the brick cache on 3 ranks"; cat "$dir/cache-3.log"; fail=1
fi

# A .pvtu (a simulation's pieces): each rank reads its share of the pieces, the cells are
# redistributed into one k-d box per rank (clipped, MPI_Alltoallv, welded); the image is
# the single-process image of the mesh the pieces were cut from.
pvtu="$(dirname "$mesh")/../tests/io/data/pvtu/post.pvtu"
"$ptvr" render "$mesh" --renderer reference --size 96,72 -o "$dir/pvtu-single.exr" >/dev/null 2>&1
for n in 2 3 4 8; do
  if timeout 120 "${run[@]}" -np "$n" "$ptvr" render "$pvtu" --renderer reference --size 96,72 --stats \
      -o "$dir/pvtu-$n.exr" >"$dir/pvtu-$n.log" 2>&1; then
    # --stats reports each rank's redistribution; the cells read add up to the mesh's, and
    # the bytes sent are the packed cells and vertices (16 bytes each, one array).
    python3 - "$dir/pvtu-$n.log" "$n" <<'PY' || { echo "FAIL: the .pvtu's --stats on $n ranks:"; cat "$dir/pvtu-$n.log"; fail=1; }
import re, sys
rows = re.findall(r"rank \d+: .*cells read (\d+), clipped (\d+), sent (\d+) with (\d+) vertices, (\d+) bytes", open(sys.argv[1]).read())
assert len(rows) == int(sys.argv[2]), rows
assert sum(int(r[0]) for r in rows) == 8750, rows
for read, clipped, cells, verts, sent in rows:
    assert int(clipped) >= int(read) and int(cells) <= int(clipped), rows
    assert int(sent) == 16 * (int(cells) + int(verts)) + 24 * (int(sys.argv[2]) - 1), rows
PY
    "$ptvr" compare "$dir/pvtu-$n.exr" "$dir/pvtu-single.exr" --rmse 1e-5 >"$dir/pvtu-$n-compare.log" 2>&1 ||
      { echo "FAIL: the .pvtu on $n ranks differs:"; cat "$dir/pvtu-$n-compare.log"; fail=1; }
  else
    echo "FAIL: the .pvtu on $n ranks"; cat "$dir/pvtu-$n.log"; fail=1
  fi
done

# A time series plays across ranks (each reads every step, the next one ahead), each
# frame equal to the single-process one.
series="$(dirname "$mesh")/../tests/play/data/two.pvd"
if [[ -e "$series" ]]; then
  "$ptvr" play "$series" --renderer raycast --max-opacity 1 --size 64,48 -o "$dir/play-single/%02d.exr" >/dev/null 2>&1
  if timeout 120 "${run[@]}" -np 3 "$ptvr" play "$series" --renderer raycast --max-opacity 1 --size 64,48 \
      -o "$dir/play-3/%02d.exr" >"$dir/play-3.log" 2>&1; then
    for f in "$dir"/play-single/*.exr; do
      "$ptvr" compare "$dir/play-3/$(basename "$f")" "$f" --rmse 1e-5 >/dev/null 2>&1 ||
        { echo "FAIL: play on 3 ranks, $(basename "$f") differs"; fail=1; }
    done
    [[ $(ls "$dir/play-3" | wc -l) == 2 ]] || { echo "FAIL: play on 3 ranks wrote $(ls "$dir/play-3" | wc -l) frames"; fail=1; }
  else
    echo "FAIL: play on 3 ranks"; cat "$dir/play-3.log"; fail=1
  fi
  # A step no rank can read is skipped on all of them (they agree on every step).
  mesh_abs=$(cd "$(dirname "$mesh")" && pwd)/$(basename "$mesh")
  printf '<?xml version="1.0"?>\n<VTKFile type="Collection" version="0.1">\n  <Collection>\n    <DataSet timestep="0" file="%s"/>\n    <DataSet timestep="1" file="%s"/>\n    <DataSet timestep="2" file="%s"/>\n  </Collection>\n</VTKFile>\n' \
    "$mesh_abs" "$dir/missing.vtk" "$mesh_abs" >"$dir/gap.pvd"
  timeout 120 "${run[@]}" -np 3 "$ptvr" play "$dir/gap.pvd" --size 32,24 -o "$dir/play-gap/%02d.png" \
    >"$dir/play-gap.log" 2>&1
  grep -q "wrote 2 of 3 frames" "$dir/play-gap.log" || { echo "FAIL: play with a missing step on 3 ranks:"; cat "$dir/play-gap.log"; fail=1; }
else
  echo "FAIL: no series at $series"; fail=1
fi

# bench across 3 ranks: every mode drawn by all, rank 0 renders the reference and writes
# results.csv (the mode's row ok, its RMSE against the reference within the bar).
# A playback scene plays its series across the ranks, in step (a frame per step, the last
# compared with its reference), with and without prefetch.
series_abs=$(cd "$(dirname "$series")" && pwd)/$(basename "$series")
printf '[{"name": "post", "mesh": "%s", "size": [64, 48]},\n {"name": "two", "series": "%s", "size": [64, 48], "prefetch": [0, 1], "static_frames": 2}]\n' \
  "$(cd "$(dirname "$mesh")" && pwd)/$(basename "$mesh")" "$series_abs" >"$dir/bench.json"
if timeout 180 "${run[@]}" -np 3 "$ptvr" bench "$dir/bench.json" --modes default --frames 2 --no-plot \
    -o "$dir/bench-3" >"$dir/bench-3.log" 2>&1; then
  python3 - "$dir/bench-3/results.json" <<'PY' || { echo "FAIL: bench on 3 ranks:"; cat "$dir/bench-3.log"; fail=1; }
import json, sys
report = json.load(open(sys.argv[1]))
assert not report["skipped"], report["skipped"]
scenes = {s["name"]: s for s in report["scenes"]}
assert set(scenes) == {"post", "two"}, list(scenes)
for name, s in scenes.items():
    rows = [m for m in s["modes"] if not m["is_reference"]]
    assert rows and all(m["status"] == "ok" for m in rows), (name, rows)
    assert all(m["error"]["rmse"] <= 0.002 for m in rows), (name, [m["error"] for m in rows])
plays = [m for m in scenes["two"]["modes"] if "playback" in m]
assert len(plays) == 2 and all(m["playback"]["rendered"] == 2 for m in plays), plays
PY
else
  echo "FAIL: bench on 3 ranks"; cat "$dir/bench-3.log"; fail=1
fi

# A command line that differs across ranks (MPMD launch) is refused, naming the rank.
timeout 60 "${run[@]}" -np 1 "$ptvr" render "$mesh" --size 32,24 -o "$dir/never.exr" : \
  -np 1 "$ptvr" render "$mesh" --size 48,24 -o "$dir/never.exr" >"$dir/differ.log" 2>&1
rc=$?
((rc != 0)) || { echo "FAIL: differing command lines ran"; fail=1; }
grep -q "rank 1's command line differs from rank 0's" "$dir/differ.log" ||
  { echo "FAIL: the refusal does not name the rank:"; cat "$dir/differ.log"; fail=1; }
[ -e "$dir/never.exr" ] && { echo "FAIL: an image was written"; fail=1; }
exit $fail
