#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Long test: all 220 bench2drive220 routes with the expert and with the blind lane-follow
baseline, then the outcome table's invariants (scripts/outcome_table.py --check): every route
ran, per type the expert's success rate >= the baseline's, and no type where the baseline never
fails unless scenarios/suites/bench2drive220_blind_passes.md explains it.

Usage: bench2drive220_outcomes_test.py LOOPBENCH_BINARY OUT_DIR [--workers N]
"""
import argparse
import os
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))


def main():
    parser = argparse.ArgumentParser()
    parser.add_argument("loopbench")
    parser.add_argument("out")
    parser.add_argument("--workers", default="2")
    args = parser.parse_args()
    runs = {}
    for agent in ("expert", "lane-follow"):
        out = os.path.join(args.out, agent)
        subprocess.run([args.loopbench, "run", "--suite", "bench2drive220", "--agent", agent,
                        "--workers", args.workers, "--out", out, "--overwrite"],
                       check=True, cwd=ROOT, stdout=subprocess.DEVNULL)
        runs[agent] = out
    table = subprocess.run([sys.executable, os.path.join(ROOT, "scripts", "outcome_table.py"),
                            runs["expert"], runs["lane-follow"], "--check"],
                           cwd=ROOT, capture_output=True, text=True)
    with open(os.path.join(args.out, "outcomes.md"), "w") as f:
        f.write(table.stdout)
    print(table.stdout)
    print(table.stderr, file=sys.stderr)
    return table.returncode


if __name__ == "__main__":
    sys.exit(main())
