#!/usr/bin/env bash
# An interrupted render leaves no partial output and no stray temporary file:
# `ptvr render` of a large image is sent SIGINT, then SIGTERM, mid-render; the output
# must not exist afterwards and nothing named like it may be left in the folder.
#   interrupted_render.sh <ptvr> <mesh> <scratch folder>
set -u
# Job control: without it bash starts background jobs with SIGINT ignored, and the
# render would never see the SIGINT this test sends.
set -m
ptvr="$1" mesh="$2" dir="$3"
rm -rf "$dir" && mkdir -p "$dir"
fail=0
for sig in INT TERM; do
  out="$dir/big-$sig.png"
  "$ptvr" render "$mesh" --renderer reference --size 4096,4096 -o "$out" >"$dir/log-$sig.txt" 2>&1 &
  pid=$!
  sleep 1
  if ! kill -0 "$pid" 2>/dev/null; then
    echo "render exited within 1 s, before SIGINT/SIGTERM could interrupt it:"; cat "$dir/log-$sig.txt"
    fail=1
    continue
  fi
  kill "-$sig" "$pid"
  for _ in $(seq 50); do kill -0 "$pid" 2>/dev/null || break; sleep 0.2; done
  if kill -0 "$pid" 2>/dev/null; then
    echo "SIG$sig: the render is still running 10 s after the signal"
    kill -9 "$pid"
    fail=1
  fi
  wait "$pid"
  rc=$?
  if ((rc == 0)); then
    echo "SIG$sig: the render finished (rc 0) instead of being interrupted; inconclusive"
    fail=1
  fi
  if [[ -e "$out" ]]; then
    echo "SIG$sig: the output $out exists after the interrupted render"
    fail=1
  fi
  stray=$(find "$dir" -name "big-$sig.png?*")
  if [[ -n "$stray" ]]; then
    echo "SIG$sig: stray temporary files: $stray"
    fail=1
  fi
  echo "SIG$sig: render exited with $rc; no output, no temporary file"
done
exit $fail
