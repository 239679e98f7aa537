#!/usr/bin/env bash
# Runs every test from scratch: install what is missing, configure a fresh build
# tree, build, run ctest. Prints the time of each phase.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TUTRACE_TEST_BUILD:-$root/build-test}"
source "$root/scripts/deps.sh"
source "$root/scripts/real_data.sh"
phase() { printf '\n=== %s (%s)\n' "$1" "$(date +%T)"; phase_start=$(date +%s); }
phase_end() { printf '=== %s took %ds\n' "$1" "$(( $(date +%s) - phase_start ))"; }

phase "dependencies"; tutrace_install_deps; phase_end "dependencies"
phase "configure"; rm -rf "$build"; cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release >/dev/null; phase_end "configure"
phase "build"; cmake --build "$build" -j2; phase_end "build"
phase "tests"; (cd "$build" && ctest --output-on-failure -j2); phase_end "tests"
