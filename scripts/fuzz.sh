#!/usr/bin/env bash
# Runs every libFuzzer target for a fixed time from its seed corpus (fuzz/corpus/<target>/,
# never modified: new inputs go to a scratch folder). A crash, sanitizer report, leak,
# timeout (10 s on one input) or out-of-memory fails the script; the input that did it
# is left in fuzz-artifacts/ to turn into a regression test.
# Usage: scripts/fuzz.sh [SECONDS per target, default 30] [target ...]
# Needs the tree built by scripts/sanitize.sh (build-asan/).
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
build="${TUTRACE_ASAN_BUILD:-$root/build-asan}"
seconds="${1:-30}"
shift || true
targets=("$@")
if [ ${#targets[@]} -eq 0 ]; then targets=(fuzz_mask_decode fuzz_label_decode fuzz_sequence_names fuzz_shape_json fuzz_project_file fuzz_contour fuzz_cli_options
  fuzz_gui_command_line fuzz_exr_decode fuzz_tiff_decode fuzz_video_decode); fi
source "$root/scripts/sanitizer_env.sh"
artifacts="$root/fuzz-artifacts"
mkdir -p "$artifacts"
for t in "${targets[@]}"; do
  scratch="$(mktemp -d)"
  start=$(date +%s)
  echo "--- fuzz $t for ${seconds}s"
  # -print_final_stats gives the execution count reported in docs/reliability.md.
  if ! "$build/fuzz/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 -print_final_stats=1 \
      -artifact_prefix="$artifacts/$t-" "$scratch" "$root/fuzz/corpus/$t" 2>"$scratch.log"; then
    tail -n 60 "$scratch.log"
    echo "--- fuzz $t FAILED (input saved under $artifacts/)"
    rm -rf "$scratch" "$scratch.log"
    exit 1
  fi
  grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$scratch.log" | sed "s/^/    /" || true
  echo "--- fuzz $t ok in $(( $(date +%s) - start ))s"
  rm -rf "$scratch" "$scratch.log"
done
