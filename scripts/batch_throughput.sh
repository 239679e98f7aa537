#!/usr/bin/env bash
# Measures `tutrace batch` in shots per hour: one manifest of the bundled sample and
# every real sequence (TUTRACE_REAL_DATA, see scripts/real_data.sh), traced into a
# temporary folder with the product preset, then run again to show every shot skipped.
# usage: scripts/batch_throughput.sh [TUTRACE]   (default: build/core/tutrace)
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"
tutrace="${1:-$root/build/core/tutrace}"
source "$root/scripts/real_data.sh"
real="${TUTRACE_REAL_DATA:?set TUTRACE_REAL_DATA to the folder of the real sequences}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
{
  echo "name,input,output,exports"
  echo "sample,$root/assets/sample,out/sample.json,nk=out/sample.nk"
  for seq in "$real"/*/; do
    name="$(basename "$seq")"
    echo "$name,$seq,out/$name.json,nk=out/$name.nk"
  done
} > "$work/shots.csv"
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2 | sed 's/^ //')"
"$tutrace" batch "$work/shots.csv" --progress lines 2>&1 | grep -v '%'
"$tutrace" batch "$work/shots.csv" -q
