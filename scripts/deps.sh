#!/usr/bin/env bash
# Installs the Debian 12 packages Tutrace builds with, when they are missing.
# Sourced by run.sh and test.sh; nothing is downloaded from anywhere else.
set -euo pipefail

TUTRACE_PACKAGES=(build-essential cmake pkg-config zlib1g-dev libstb-dev libjpeg62-turbo-dev libgtest-dev
  nlohmann-json3-dev libcli11-dev
  libimgui-dev libglfw3-dev libosmesa6-dev libgl-dev libgl1-mesa-dri xvfb xauth fonts-dejavu-core)
# Real readers for the export round trips (tests fail without them): librlottie-dev
# (Lottie), blender (Mask editor, about 170 packages), chromium (SVG), python3 (Nuke stand-in),
# nodejs (runs the After Effects script against its stand-in).
TUTRACE_PACKAGES+=(librlottie-dev blender chromium python3 nodejs)
# The evaluation bench (tutrace-bench-compare): libpotrace in-process (linked by the
# bench library and the tests), the potrace CLI for its wall-time row.
TUTRACE_PACKAGES+=(libpotrace-dev potrace)
# The Python module (python/) and its tests; pip installs it with setuptools and wheel.
TUTRACE_PACKAGES+=(pybind11-dev python3-dev python3-numpy python3-pytest python3-setuptools python3-wheel)
# Mask inputs: OpenEXR frames, TIFF pages, video files (FFmpeg's libraries).
TUTRACE_PACKAGES+=(libopenexr-dev libtiff-dev libdeflate-dev libavformat-dev libavcodec-dev libavutil-dev libswscale-dev)

tutrace_install_deps() {
  local missing=()
  for p in "${TUTRACE_PACKAGES[@]}" "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
  done
  if [ ${#missing[@]} -eq 0 ]; then return 0; fi
  echo "tutrace: installing Debian packages: ${missing[*]}"
  local sudo=""
  if [ "$(id -u)" -ne 0 ]; then sudo="sudo"; fi
  $sudo apt-get update -qq
  DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends "${missing[@]}" >/dev/null
}

# Only for the reliability builds (scripts/sanitize.sh, fuzz.sh, tsan.sh, called by
# .ci/run): clang, and its sanitizer and libFuzzer run-time libraries.
TUTRACE_RELIABILITY_PACKAGES=(clang libclang-rt-14-dev)
