#!/usr/bin/env bash
# Builds the whole project with clang, AddressSanitizer + UndefinedBehaviorSanitizer
# (TUTRACE_SANITIZE) and the libFuzzer targets (TUTRACE_FUZZ) in one tree, then runs
# the full test suite in it. Any sanitizer report aborts the process, so the test
# fails. The tree (build-asan/) is reused by scripts/fuzz.sh.
# Usage: scripts/sanitize.sh [--no-tests]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TUTRACE_ASAN_BUILD:-$root/build-asan}"
source "$root/scripts/deps.sh"
source "$root/scripts/real_data.sh"
tutrace_install_deps "${TUTRACE_RELIABILITY_PACKAGES[@]}"
source "$root/scripts/sanitizer_env.sh"

cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DTUTRACE_SANITIZE=ON -DTUTRACE_FUZZ=ON >/dev/null
cmake --build "$build" -j2
if [ "${1:-}" != "--no-tests" ]; then
  (cd "$build" && ctest --output-on-failure -j2)
fi
