#!/usr/bin/env bash
# Builds the libFuzzer targets with clang in build/fuzz and runs them for a bounded time.
#
#   tools/fuzz.sh                 every target, 60 s each
#   tools/fuzz.sh off 600         one target (off ucd tf pvd iso scene), 600 s
#   tools/fuzz.sh all 120         every target, 120 s each
#
# clang is not needed by the normal build or CI; when it is missing this script installs
# it from Debian (clang and libclang-rt-14-dev, which holds libFuzzer and the sanitizer
# runtimes). The working corpus grows in build/fuzz/corpus/<target> (seeded from
# tests/fuzz/corpus/<target>); crashes, leaks and timeouts land in
# build/fuzz/crashes/<target>/. Copy a crash file into tests/fuzz/crashes/<target>/ when
# you fix it: ptvr_fuzz_replay_test replays those in every normal build.
# One process, one thread (libFuzzer's default without -jobs/-workers): the machine is
# shared.
set -euo pipefail

root="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
build="${PTVR_FUZZ_BUILD:-$root/build/fuzz}"
targets_all=(off ucd vtu tf pvd iso scene)
target="${1:-all}"
seconds="${2:-60}"

if [[ "$target" == "all" ]]; then
  targets=("${targets_all[@]}")
else
  ok=0
  for t in "${targets_all[@]}"; do [[ "$t" == "$target" ]] && ok=1; done
  if ((!ok)); then
    echo "fuzz.sh: unknown target '$target'; valid: all ${targets_all[*]}" >&2
    exit 2
  fi
  targets=("$target")
fi
if ! [[ "$seconds" =~ ^[0-9]+$ ]] || ((seconds < 1)); then
  echo "fuzz.sh: seconds must be a positive whole number, got '$seconds'" >&2
  exit 2
fi

if ! command -v clang++ >/dev/null || ! ls /usr/lib/llvm-*/lib/clang/*/lib/linux/libclang_rt.fuzzer-x86_64.a >/dev/null 2>&1 ||
    ! ls /usr/lib/llvm-*/lib/libomp.so >/dev/null 2>&1; then
  echo "fuzz.sh: installing clang and its fuzzer runtime from Debian"
  SUDO=""
  if [ "$(id -u)" -ne 0 ]; then SUDO=sudo; fi
  export DEBIAN_FRONTEND=noninteractive
  $SUDO apt-get update -qq
  # libomp-14-dev: the top-level CMakeLists finds OpenMP, which clang needs from LLVM.
  $SUDO apt-get install -y -qq --no-install-recommends clang libclang-rt-14-dev libomp-14-dev
fi

flags="-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer -g"
if [[ ! -f "$build/build.ninja" ]]; then
  cmake -S "$root" -B "$build" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang -DCMAKE_CXX_COMPILER=clang++ \
    -DCMAKE_C_FLAGS="$flags" -DCMAKE_CXX_FLAGS="$flags" \
    -DPTVR_FUZZ=ON -DPTVR_BUILD_BENCHMARKS=OFF >/dev/null
fi
cmake --build "$build" -j2 --target "${targets[@]/#/ptvr_fuzz_}"

export ASAN_OPTIONS="${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1}"
export UBSAN_OPTIONS="${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}"
status=0
for t in "${targets[@]}"; do
  corpus="$build/corpus/$t"
  crashes="$build/crashes/$t"
  mkdir -p "$corpus" "$crashes"
  cp -n "$root/tests/fuzz/corpus/$t/"* "$corpus/" 2>/dev/null || true
  echo "fuzz.sh: $t for $seconds s (corpus $corpus, crashes $crashes)"
  log="$build/fuzz-$t.log"
  if "$build/tests/fuzz/ptvr_fuzz_$t" "$corpus" -max_total_time="$seconds" -timeout=10 \
      -rss_limit_mb=2048 -max_len=16384 -print_final_stats=1 \
      -artifact_prefix="$crashes/" >"$log" 2>&1; then
    :
  else
    status=1
    echo "fuzz.sh: $t FOUND A PROBLEM; see $log and $crashes/" >&2
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb|^#[0-9]+.*DONE" "$log" | sed "s/^/  $t: /" || true
done
exit $status
