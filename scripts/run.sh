#!/usr/bin/env bash
# Main job: install what is missing, build, and trace the bundled sample
# (assets/sample) with the CLI. Output goes to out/sample/.
# Usage: scripts/run.sh [extra tutrace options]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
source "$root/scripts/deps.sh"
tutrace_install_deps
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build "$root/build" -j2 --target tutrace
mkdir -p "$root/out/sample"
"$root/build/core/tutrace" eval "$root/assets/sample" -o "$root/out/sample/shape.json" \
  --json "$root/out/sample/report.json" --overlay "$root/out/sample/overlay" "$@"
echo "tutrace: shape written to $root/out/sample/shape.json (report.json and overlay/ beside it)"
