#!/usr/bin/env bash
# Quick start 1: set up, build, and run the built-in expert over the default suite.
# Extra arguments go to `loopbench run` (e.g. --suite FILE --agent lane-follow --out DIR).
set -euo pipefail
cd "$(dirname "$0")/.."
scripts/setup.sh
scripts/build.sh
export SUMO_HOME="${SUMO_HOME:-/usr/share/sumo}"
exec build/bin/loopbench run --out results/latest --overwrite "$@"
