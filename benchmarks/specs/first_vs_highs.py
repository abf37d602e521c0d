#!/usr/bin/env python3
"""Issue 29's "speed the air needs": ours' first verified plan against native HiGHS's first
incumbent on the very model the planner exports, on the three paper specs and on chosen
members of members.tsv, ROUNDS times each, the solvers alternating (and the binaries, when
several --vernacopter are given); prints the medians, wall and CPU.

Ours: `solve --first-plan --no-polish --json` (no export in the timed run, so that its CPU is
the plan's); wall is its first_plan_seconds, CPU the process's. HiGHS (one thread,
mip_rel_gap as run_specs.py, stopped at its first incumbent by mip_max_improving_sols = 1):
wall is the time on that incumbent's log line, CPU the process's.

usage: benchmarks/specs/first_vs_highs.py [--vernacopter BIN ...] [--highs BIN] [--rounds 3]
                                          [--member ID ...] [--no-paper]
"""
import argparse
import os
import pathlib
import statistics
import sys
import tempfile

here = pathlib.Path(__file__).resolve().parent
sys.path.insert(0, str(here.parent))
from run_specs import fmt, highs_first, members, ours, root  # noqa: E402

paper = [("reach_avoid_gpt4o", "reach_avoid"), ("treasure_hunt_gpt4o", "treasure_hunt"),
         ("treasure_hunt_until", "treasure_hunt")]


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vernacopter", action="append")
    ap.add_argument("--highs", default="/work/highs-src/build/bin/highs")
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--member", action="append", default=[])
    ap.add_argument("--no-paper", action="store_true")
    a = ap.parse_args()
    bins = a.vernacopter or [str(root / "build/release/tools/vernacopter")]
    cases = [] if a.no_paper else [
        (n, s, (root / "tests/data/specs" / f"{n}.txt").read_text().strip()) for n, s in paper]
    by_id = {m["id"]: m for m in members("")}
    for i in a.member:
        if i not in by_id:
            print(f"first_vs_highs.py: no member {i!r} in members.tsv", file=sys.stderr)
            sys.exit(2)
        cases.append((i, by_id[i]["scene"], by_id[i]["spec"]))
    mps = os.path.join(tempfile.mkdtemp(), "m.mps")
    for k, b in enumerate(bins):
        print(f"ours{k}: {b}" + (" (HiGHS runs on its model)" if k == 0 else ""))
    print()
    print("| spec | " + " | ".join(f"ours{k} first plan: wall / CPU [s]" for k in range(len(bins)))
          + " | HiGHS first incumbent: wall / CPU [s] | runs |")
    print("|---|" + "---|" * (len(bins) + 2))
    for name, scene, spec in cases:
        # The model of the first binary (the one HiGHS is compared with)
        ours(bins[0], scene, spec, 0.01, ["--first-plan", "--export-mps", mps])
        w = [[] for _ in bins] + [[]]
        c = [[] for _ in bins] + [[]]
        for k in range(a.rounds):
            for j, b in enumerate(bins):
                r = ours(b, scene, spec, a.time_limit, ["--first-plan", "--no-polish"])
                ok = r["status"] == "satisfied" and r["first"] is not None
                w[j].append(r["first"] if ok else float("inf"))
                c[j].append(r["cpu"] if ok else float("inf"))
            h = highs_first(a.highs, mps, a.time_limit)
            w[-1].append(h["first"] if h["first"] is not None else float("inf"))
            c[-1].append(h["cpu"] if h["first"] is not None else float("inf"))
            print(f"{name} round {k + 1}: " + "; ".join(
                f"{fmt(x[-1])} / {fmt(y[-1])}" for x, y in zip(w, c)), file=sys.stderr)
        med = lambda xs: fmt(statistics.median(xs))
        print(f"| {name} | " + " | ".join(f"{med(x)} / {med(y)}" for x, y in zip(w, c))
              + f" | {a.rounds} |")
    os.unlink(mps) if os.path.exists(mps) else None


if __name__ == "__main__":
    main()
