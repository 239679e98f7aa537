#!/usr/bin/env bash
# Measures this build's shapes beside a reference build's (docs/evaluation.md): builds
# the `tutrace` CLI of COMMIT (default 891091a) in a git worktree under build/, then runs
# tutrace-bench-compare with --reference-cli on it, which measures the reference's shapes
# with the same metrics on the same masks and times both CLIs. Options after COMMIT (or
# after --) go to the bench, e.g. --no-vtracer --no-sweep --no-timing -o build/ref.md.
# usage: scripts/bench_reference.sh [COMMIT] [BENCH OPTIONS...]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TUTRACE_BUILD:-$root/build}"
commit=891091a
if [ $# -gt 0 ] && [ "${1#-}" = "$1" ]; then commit="$1"; shift; fi
[ "${1:-}" = "--" ] && shift
source "$root/scripts/real_data.sh"
launcher=()
if command -v ccache >/dev/null; then launcher=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache); fi

reference="$build/reference-$commit"
if [ ! -e "$reference/src/.git" ]; then
  git -C "$root" worktree add --detach "$reference/src" "$commit"
fi
cmake -S "$reference/src" -B "$reference/build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$reference/build" -j2 --target tutrace

[ -f "$build/CMakeCache.txt" ] || cmake -S "$root" -B "$build" -DCMAKE_BUILD_TYPE=Release "${launcher[@]}" >/dev/null
cmake --build "$build" -j2 --target tutrace-bench-compare
"$build/bench/tutrace-bench-compare" --reference-cli "$reference/build/core/tutrace" "$@"
