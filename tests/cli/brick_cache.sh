#!/usr/bin/env bash
# The brick cache from the command line (issue #18): `ptvr convert --bricks` writes it,
# `ptvr render --brick-cache` draws from it without reading the mesh, bit for bit the
# image of the same bricks in memory; a stale (the mesh touched), corrupt or truncated
# cache is found and written anew, never rendered; a write that runs out of room (a
# file-size limit standing in for a full disk) or is killed leaves no cache a later run
# trusts; without a budget an unusable cache is an error that says what to give.
#   brick_cache.sh <ptvr> <mesh> <scratch folder>
set -u
ptvr="$1" src="$2" dir="$3"
rm -rf "$dir" && mkdir -p "$dir"
cp "$src" "$dir/mesh.vtk"
mesh="$dir/mesh.vtk" cache="$dir/mesh.bricks"
fail=0
check() {  # check <description> <command...>: the command must succeed
  local what="$1"; shift
  if ! "$@" >"$dir/last.log" 2>&1; then echo "FAIL: $what"; cat "$dir/last.log"; fail=1; fi
}
expect_log() {  # expect_log <description> <regex>: the last command's output matches
  if ! grep -Eq -- "$2" "$dir/last.log"; then echo "FAIL: $1: no /$2/ in:"; cat "$dir/last.log"; fail=1; fi
}
render=("$ptvr" render "$mesh" --size 64,48 --renderer raycast)

check "convert --bricks" "$ptvr" convert "$mesh" --bricks "$cache" --gpu-memory 120K
expect_log "convert says what it wrote" "wrote the brick cache .*mesh.bricks: [0-9]+ bricks"
check "render in memory" "${render[@]}" --gpu-memory 120K -o "$dir/memory.exr"
check "render from the cache" "${render[@]}" --brick-cache "$cache" --stats -o "$dir/cache.exr"
expect_log "the cache is read, not the mesh" "reader: brick cache .*mesh.bricks: [0-9]+ bricks"
expect_log "streamed bricks are read from it" "bytes read from cache: [1-9]"
check "the same image" "$ptvr" compare "$dir/cache.exr" "$dir/memory.exr" --rmse 0 --max-abs 0

rewritten() {  # rewritten <description> <why regex>: the next render finds it and writes it anew
  check "$1: render" "${render[@]}" --brick-cache "$cache" --gpu-memory 120K -o "$dir/again.exr"
  expect_log "$1" "brick cache .*mesh.bricks: $2.*; writing it"
  check "$1: the same image" "$ptvr" compare "$dir/again.exr" "$dir/memory.exr" --rmse 0 --max-abs 0
}
touch -d '+1 minute' "$mesh"
rewritten "the mesh touched" "stale: .*mesh.vtk changed since the cache was made"
printf '\xff' | dd of="$cache/bricks.bin" bs=1 seek=100 conv=notrunc status=none
rewritten "a flipped byte" "corrupt: brick 0 in .* does not match its checksum"
truncate -s 1000 "$cache/bricks.bin"
rewritten "cut short" "truncated: .*bricks.bin has 1000 bytes"
rm "$cache/manifest.json"
rewritten "no manifest" "incomplete: no manifest.json"

# Out of room: the write fails with the system's reason and leaves nothing.
rm -rf "$cache"
(trap '' XFSZ; ulimit -f 64; exec "$ptvr" convert "$mesh" --bricks "$cache" --gpu-memory 120K) >"$dir/last.log" 2>&1
rc=$?
if ((rc == 0)); then echo "FAIL: convert under a 64 KiB file limit succeeded"; fail=1; fi
expect_log "the write's error" "brick cache: cannot write .*mesh.bricks.partial-[^/]+-[0-9]+/bricks.bin: File too large"
left=$(find "$dir" -maxdepth 1 -name 'mesh.bricks*')
if [[ -n "$left" ]]; then echo "FAIL: a failed write left $left"; fail=1; fi
# Killed mid-write (SIGXFSZ's default): what it left is not trusted, and goes.
{ (ulimit -f 64; exec "$ptvr" convert "$mesh" --bricks "$cache" --gpu-memory 120K) >"$dir/last.log" 2>&1; } 2>/dev/null
check "after a killed write, render" "${render[@]}" --brick-cache "$cache" --gpu-memory 120K -o "$dir/again.exr"
expect_log "after a killed write" "brick cache .*mesh.bricks: absent; writing it"
left=$(find "$dir" -maxdepth 1 -name 'mesh.bricks.*')
if [[ -n "$left" ]]; then echo "FAIL: the killed write's $left was not cleaned up"; fail=1; fi

# Without a budget: a usable cache is drawn with its own, a stale one is cut again with
# the budget it was cut with, and one without a readable manifest is an error.
check "no budget, a good cache" "${render[@]}" --brick-cache "$cache" -o "$dir/again.exr"
touch -d '+2 minutes' "$mesh"
check "no budget, a stale cache" "${render[@]}" --brick-cache "$cache" -o "$dir/again.exr"
expect_log "no budget, a stale cache" "stale: .*; writing it with the budget it was cut with"
check "cut as it was" "$ptvr" compare "$dir/again.exr" "$dir/memory.exr" --rmse 0 --max-abs 0
rm -rf "$cache"
"${render[@]}" --brick-cache "$cache" -o "$dir/never.exr" >"$dir/last.log" 2>&1 && { echo "FAIL: rendered without a cache or budget"; fail=1; }
expect_log "no budget, no cache" "--brick-cache .*mesh.bricks: absent; give --brick-cells N or --gpu-memory SIZE to write it"
[[ -e "$dir/never.exr" ]] && { echo "FAIL: an image was written"; fail=1; }
exit $fail
