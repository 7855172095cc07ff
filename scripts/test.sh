#!/usr/bin/env bash
# Quick start 2: set up, build, and run the test suite (everything but the `long` label).
# LOOPBENCH_TEST_LABELS=all runs the long whole-suite tests too.
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh "$@"
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
if [ "${LOOPBENCH_TEST_LABELS:-}" = "all" ]; then
  ctest --test-dir build --output-on-failure -j2
else
  ctest --test-dir build --output-on-failure -j2 -LE long
fi
