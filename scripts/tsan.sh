#!/usr/bin/env bash
# ThreadSanitizer run of the core's threaded parts: parallel frame decoding
# (mask_sequence.cpp), parallelFor in the pipeline stages (contours, matching,
# temporal pruning), cancellation from another thread. Builds the core and the test
# suite with clang -fsanitize=thread in build-tsan/ and runs the tests that exercise
# them; any data race aborts the test. Not in CI (a second full build); run by hand.
# Usage: scripts/tsan.sh [gtest filter, default: the pipeline and loading tests]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TUTRACE_TSAN_BUILD:-$root/build-tsan}"
filter="${1:-Pipeline*:Threads*:MaskSequence*:RealSequences*:Davis*:BadInputs*:Cli*:AtomicWrite*}"
source "$root/scripts/deps.sh"
source "$root/scripts/real_data.sh"
tutrace_install_deps "${TUTRACE_RELIABILITY_PACKAGES[@]}"
source "$root/scripts/sanitizer_env.sh"
cmake -S "$root" -B "$build" -DCMAKE_CXX_COMPILER=clang++ -DCMAKE_BUILD_TYPE=RelWithDebInfo \
  -DCMAKE_CXX_FLAGS="-fsanitize=thread" -DCMAKE_EXE_LINKER_FLAGS="-fsanitize=thread" >/dev/null
cmake --build "$build" -j2 --target tutrace_tests tutrace
"$build/tests/tutrace_tests" --gtest_filter="$filter"
