#!/usr/bin/env python3
# SPDX-FileCopyrightText: 2026 The loopbench authors
# SPDX-License-Identifier: Apache-2.0
"""Per-type outcome table of two runs of the same suite (default: expert vs lane-follow).

Usage: scripts/outcome_table.py CAREFUL_RUN BLIND_RUN [--explained FILE] [--check] > table.md

Each RUN is a loopbench results folder. A type where the blind baseline never fails is flagged:
the scenario then does not test what it claims, unless FILE (default:
scenarios/suites/bench2drive220_blind_passes.md, lines `- **Type**: reason`) explains why it
cannot fail by design. With --check the exit status is 1 when an invariant does not hold:
  * every route ran in both runs (none refused or crashed: "Failed - Scenario refused", ...);
  * for every type the careful planner's success rate is >= the blind baseline's;
  * no type where the blind baseline never fails, unless it is explained.
The problems go to stderr.
"""
import argparse
import collections
import json
import os
import re
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
DEFAULT_EXPLAINED = os.path.join(ROOT, "scenarios", "suites", "bench2drive220_blind_passes.md")
# Statuses of routes that did not run or could not finish for the harness's reasons.
NOT_RUN = ("Failed - Scenario refused", "Failed - Simulation crashed",
           "Failed - Agent couldn't be set up")


def not_run(record):
    # "Failed - TickRuntime" is also the route's game-time limit (a driving outcome); only a
    # worker killed on the wall clock leaves it with no game time.
    if record["status"] == "Failed - TickRuntime":
        return not record.get("meta", {}).get("duration_game")
    return record["status"] in NOT_RUN


def records(folder):
    with open(os.path.join(folder, "merged.json")) as f:
        return json.load(f)["_checkpoint"]["records"]


def success(record):
    if record["status"] not in ("Completed", "Perfect"):
        return False
    return all(not v for k, v in record["infractions"].items() if k != "min_speed_infractions")


def by_type(folder):
    table = collections.defaultdict(list)
    for record in records(folder):
        table[record.get("scenario_name") or "?"].append(record)
    return table


def explained_types(path):
    if not path or not os.path.exists(path):
        return {}
    found = {}
    with open(path) as f:
        for line in f:
            m = re.match(r"- \*\*(\w+)\*\*: (.*)", line)
            if m:
                found[m.group(1)] = m.group(2)
    return found


def ds(rs):
    return sum(r["scores"]["score_composed"] for r in rs) / max(len(rs), 1)


def sr(rs):
    return 100.0 * sum(success(r) for r in rs) / max(len(rs), 1)


def main():
    parser = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    parser.add_argument("careful")
    parser.add_argument("blind")
    parser.add_argument("--explained", default=DEFAULT_EXPLAINED)
    parser.add_argument("--check", action="store_true")
    args = parser.parse_args()
    careful, blind = by_type(args.careful), by_type(args.blind)
    explained = explained_types(args.explained)
    problems = []
    for name, run in ((args.careful, careful), (args.blind, blind)):
        for rs in run.values():
            for r in rs:
                if not_run(r):
                    problems.append(f"{r['route_id']} did not run in {name}: {r['status']}")
    print(f"| type | routes | {args.careful.rstrip('/').split('/')[-1]} DS | SR | "
          f"{args.blind.rstrip('/').split('/')[-1]} DS | SR | blind fails | flag |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for name in sorted(set(careful) | set(blind)):
        c, b = careful.get(name, []), blind.get(name, [])
        blind_fails = sum(not success(r) for r in b)
        flags = []
        if not blind_fails:
            if name in explained:
                flags.append("blind baseline never fails: by design (explained)")
            else:
                flags.append("blind baseline never fails")
                problems.append(f"{name}: the blind baseline never fails and "
                                f"{os.path.relpath(args.explained, ROOT)} does not explain why")
        if sr(c) < 100.0:
            flags.append("expert fails")
        if sr(c) < sr(b):
            flags.append("blind does better")
            problems.append(f"{name}: success rate {sr(c):.0f} % of the careful planner is below "
                            f"the blind baseline's {sr(b):.0f} %")
        print(f"| {name} | {len(c)} | {ds(c):.2f} | {sr(c):.0f} | {ds(b):.2f} | {sr(b):.0f} | "
              f"{blind_fails}/{len(b)} | {'; '.join(flags)} |")
    for problem in problems:
        print(problem, file=sys.stderr)
    if args.check and problems:
        sys.exit(1)


if __name__ == "__main__":
    main()
