#!/usr/bin/env bash
# Faults under mpirun (issue #19): every fault ends every rank, with an error, in under
# 30 s, and writes no image. A mesh no rank can read: the first rank's error, named. A
# command other than render: refused. A .pvtu with a piece missing or truncated: the
# first rank's error, naming the piece. A rank out of memory (bad_alloc under a data
# limit): its error, naming the cause. A rank killed mid-render (SIGKILL, as the OOM
# killer does): mpirun ends the others.
#   mpi_faults.sh <mpirun> <ptvr> <mesh> <scratch folder>
set -u
mpirun="$1" ptvr="$2" mesh="$3" dir="$4"
rm -rf "$dir" && mkdir -p "$dir"
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMP_NUM_THREADS=1
run=("$mpirun" --oversubscribe --bind-to none)
fail=0

# fails_with <label> <log> <regex> <ranks> <ptvr arguments...>: the run ends with an error
# (not by the 60 s timeout), in under 30 s, its output matching <regex>.
fails_with() {
  local label="$1" log="$2" want="$3" np="$4"
  shift 4
  local start=$SECONDS
  timeout 60 "${run[@]}" -np "$np" "$ptvr" "$@" >"$log" 2>&1
  local rc=$?
  ((rc != 0 && rc != 124)) || { echo "FAIL: $label: rc $rc"; fail=1; }
  grep -Eq "$want" "$log" || { echo "FAIL: $label: no /$want/ in:"; cat "$log"; fail=1; }
  ((SECONDS - start < 30)) || { echo "FAIL: $label took $((SECONDS - start)) s"; fail=1; }
}

fails_with "a missing mesh" "$dir/missing.log" "ptvr: error: rank 0: readMesh: .*missing.vtu" 3 \
  render "$dir/missing.vtu" -o "$dir/never.png"
(( $(grep -c "ptvr: error:" "$dir/missing.log") == 1 )) || { echo "FAIL: more than rank 0 printed the error"; fail=1; }

# A .pvtu with a piece missing, then one truncated: the error names the rank and the piece.
pieces="$(dirname "$mesh")/../tests/io/data/pvtu"
for fault in missing truncated; do
  mkdir -p "$dir/$fault" && cp "$pieces"/* "$dir/$fault/"
  if [ "$fault" = missing ]; then rm "$dir/$fault/post_2.vtu"; want="piece 2, .*post_2.vtu, is missing"
  else truncate -s 20000 "$dir/$fault/post_1.vtu"; want="post_1.vtu"; fi
  fails_with "a $fault piece" "$dir/$fault.log" "ptvr: error: rank [0-9]+: readPvtu: .*$want" 3 \
    render "$dir/$fault/post.pvtu" -o "$dir/never.png"
done

# A rank out of memory (a data limit on rank 1 alone, as a smaller node would have): every
# rank ends with rank 1's error, which says so, and no image is written.
start=$SECONDS
timeout 60 "${run[@]}" -np 1 "$ptvr" render "$mesh" --size 1600,1600 -o "$dir/never.png" : \
  -np 1 bash -c "ulimit -d 200000 && exec \"$ptvr\" render \"$mesh\" --size 1600,1600 -o \"$dir/never.png\"" \
  >"$dir/oom.log" 2>&1
rc=$?
((rc != 0 && rc != 124)) || { echo "FAIL: a rank out of memory: rc $rc"; fail=1; }
grep -Eq "ptvr: error: rank 1: .*out of memory.*ulimit -d 200000 KiB" "$dir/oom.log" ||
  { echo "FAIL: a rank out of memory: no error naming rank 1 and the cause in:"; cat "$dir/oom.log"; fail=1; }
((SECONDS - start < 30)) || { echo "FAIL: a rank out of memory took $((SECONDS - start)) s"; fail=1; }
[ -e "$dir/never.png" ] && { echo "FAIL: an image was written by a run with a rank out of memory"; fail=1; }

# Only render runs as many ranks.
timeout 60 "${run[@]}" -np 2 "$ptvr" convert "$mesh" --bricks "$dir/never.bricks" --brick-cells 1000 >"$dir/convert.log" 2>&1 &&
  { echo "FAIL: convert ran under mpirun"; fail=1; }
grep -q "under mpirun only \`ptvr render\`, \`ptvr play\` and \`ptvr bench\` run" "$dir/convert.log" || { echo "FAIL: no refusal:"; cat "$dir/convert.log"; fail=1; }
[ -e "$dir/never.bricks" ] && { echo "FAIL: a cache was written"; fail=1; }

# A long render (the reference at 2048²), one rank killed after a second.
start=$SECONDS
timeout 60 "${run[@]}" -np 3 "$ptvr" render "$mesh" --renderer reference --size 2048,2048 -o "$dir/never.png" \
  >"$dir/killed.log" 2>&1 &
job=$!
for _ in $(seq 50); do
  victim=$(pgrep -f "^$ptvr render $mesh --renderer reference --size 2048,2048" | sort -n | tail -1)
  [[ -n "$victim" ]] && break
  sleep 0.1
done
sleep 1
if [[ -z "$victim" ]]; then echo "FAIL: no rank to kill"; fail=1; else kill -9 "$victim"; fi
wait "$job"
rc=$?
((rc != 0 && rc != 124)) || { echo "FAIL: a killed rank: rc $rc (124: still running after 60 s)"; fail=1; }
((SECONDS - start < 30)) || { echo "FAIL: a killed rank took $((SECONDS - start)) s to end the run"; fail=1; }
pgrep -f "^$ptvr render $mesh --renderer reference --size 2048,2048" >/dev/null && { echo "FAIL: ranks left running"; fail=1; }
[ -e "$dir/never.png" ] && { echo "FAIL: an image was written"; fail=1; }
exit $fail
