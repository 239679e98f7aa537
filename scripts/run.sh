#!/usr/bin/env bash
# Main job: install what is missing, build, and trace the bundled sample
# (assets/sample) with the CLI. Output goes to out/sample/. With a usable display
# ($DISPLAY or $WAYLAND_DISPLAY) it opens the editor (tutrace-gui) on the sample
# instead; if the window cannot open, it falls back to the CLI.
# Usage: scripts/run.sh [extra tutrace options]
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
source "$root/scripts/deps.sh"
tutrace_install_deps
cmake -S "$root" -B "$root/build" -DCMAKE_BUILD_TYPE=Release >/dev/null
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  cmake --build "$root/build" -j2 --target tutrace-gui
  status=0
  "$root/build/app/tutrace-gui" "$root/assets/sample" || status=$?
  if [ "$status" -ne 2 ]; then exit "$status"; fi  # 2: no usable display, run the CLI
  echo "tutrace: no usable display; running the CLI instead"
fi
cmake --build "$root/build" -j2 --target tutrace
mkdir -p "$root/out/sample"
"$root/build/core/tutrace" eval "$root/assets/sample" -o "$root/out/sample/shape.json" \
  --json "$root/out/sample/report.json" --overlay "$root/out/sample/overlay" "$@"
echo "tutrace: shape written to $root/out/sample/shape.json (report.json and overlay/ beside it)"
