#!/usr/bin/env python3
"""Per-type outcome table of two runs of the same suite (default: expert vs lane-follow).

Usage: scripts/outcome_table.py CAREFUL_RUN BLIND_RUN > table.md
Each RUN is a loopbench results folder. A type where the blind baseline never fails is flagged:
the scenario then does not test what it claims (or its report must say why it cannot fail).
"""
import collections
import json
import sys


def records(folder):
    with open(f"{folder}/merged.json") as f:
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


def main():
    careful_dir, blind_dir = sys.argv[1], sys.argv[2]
    careful, blind = by_type(careful_dir), by_type(blind_dir)
    print(f"| type | routes | {careful_dir.rstrip('/').split('/')[-1]} DS | SR | "
          f"{blind_dir.rstrip('/').split('/')[-1]} DS | SR | blind fails | flag |")
    print("|---|---:|---:|---:|---:|---:|---:|---|")
    for name in sorted(careful):
        c, b = careful[name], blind.get(name, [])
        def ds(rs):
            return sum(r["scores"]["score_composed"] for r in rs) / max(len(rs), 1)
        def sr(rs):
            return 100.0 * sum(success(r) for r in rs) / max(len(rs), 1)
        blind_fails = sum(not success(r) for r in b)
        flag = "" if blind_fails else "blind baseline never fails"
        if sr(c) < 100.0:
            flag = (flag + "; " if flag else "") + "expert fails"
        print(f"| {name} | {len(c)} | {ds(c):.2f} | {sr(c):.0f} | {ds(b):.2f} | {sr(b):.0f} | "
              f"{blind_fails}/{len(b)} | {flag} |")


if __name__ == "__main__":
    main()
