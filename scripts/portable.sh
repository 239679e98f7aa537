#!/usr/bin/env bash
# The core's portable code paths (no SSE2, no little-endian word reads), built on this
# machine with TUTRACE_NO_SIMD: the core test suite, then `tutrace run` on the bundled
# sample and every real sequence (in the fast build's TUTRACE_REAL_DATA folder, or the
# one the environment variable names, when present), both presets, whose shape JSON
# must equal the fast build's byte for byte. Needs the fast build's CLI.
# Usage: scripts/portable.sh FAST_BUILD_DIR   (e.g. build-test, after scripts/test.sh)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
source "$root/scripts/real_data.sh"
fast="${1:?usage: scripts/portable.sh FAST_BUILD_DIR}"
build="${TUTRACE_PORTABLE_BUILD:-$root/build-portable}"
rm -rf "$build"
cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release -DTUTRACE_NO_SIMD=ON -DTUTRACE_BUILD_GUI=OFF >/dev/null
cmake --build "$build" -j2 --target tutrace tutrace_tests
# The core tests in two shards side by side (one per core), each to its own log.
shard_logs="$(mktemp -d)"
shard_pids=()
for shard in 0 1; do
  GTEST_TOTAL_SHARDS=2 GTEST_SHARD_INDEX=$shard "$build/tests/tutrace_tests" >"$shard_logs/$shard.log" 2>&1 &
  shard_pids+=($!)
done
shards_failed=0
for shard in 0 1; do
  if ! wait "${shard_pids[$shard]}"; then
    shards_failed=1
    tail -n 80 "$shard_logs/$shard.log"
  fi
  grep -E "^\[  (PASSED|FAILED)  \]" "$shard_logs/$shard.log" | sed "s/^/shard $shard: /" || true
done
rm -rf "$shard_logs"
if [ "$shards_failed" -ne 0 ]; then echo "portable.sh: core tests failed in the portable build" >&2; exit 1; fi
inputs=("$root/assets/sample")
real="${TUTRACE_REAL_DATA:-$(sed -n 's/^TUTRACE_REAL_DATA:PATH=//p' "$fast/CMakeCache.txt")}"
if [ -d "$real" ]; then
  for d in "$real"/*/; do inputs+=("${d%/}"); done
fi
tmp="$(mktemp -d)"
trap 'rm -rf "$tmp"' EXIT
compared=0
for input in "${inputs[@]}"; do
  for preset in product paper; do
    "$fast/core/tutrace" run "$input" --preset "$preset" -o "$tmp/fast.json" -q
    "$build/core/tutrace" run "$input" --preset "$preset" -o "$tmp/portable.json" -q
    if ! cmp -s "$tmp/fast.json" "$tmp/portable.json"; then
      echo "portable.sh: $(basename "$input") ($preset): the portable build's shape differs from the fast build's" >&2
      exit 1
    fi
    compared=$((compared + 1))
  done
done
echo "portable.sh: $compared shapes identical to the fast build's (${#inputs[@]} inputs x 2 presets)"
