#!/usr/bin/env bash
# Configures and builds loopbench into build/ (Release with debug info). Extra arguments go to CMake.
# The full compiler output is in build.log.
set -euo pipefail
cd "$(dirname "$0")/.."
# netconvert and libsumo find SUMO's schemas and typemaps here (Debian: the sumo-tools package).
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
build_dir="${LOOPBENCH_BUILD_DIR:-build}"
if ! cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=RelWithDebInfo "$@" > build.log 2>&1; then
  cat build.log; exit 1
fi
echo "build: compiling into $build_dir (log: build.log)"
if ! cmake --build "$build_dir" -j"$(nproc)" >> build.log 2>&1; then
  grep -E -A5 "error|Error" build.log | head -80
  exit 1
fi
warnings=$(grep -c "warning:" build.log || true)
echo "build: done ($warnings compiler warnings)"
