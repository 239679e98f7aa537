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
"$build/tests/tutrace_tests"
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
