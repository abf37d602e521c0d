#!/usr/bin/env python3
"""Before/after summary of run_specs.py results: per family, first verified plans of the
feasible members (verdict from the after run, which has HiGHS and cbc) under 2 s and 10 s.

usage: benchmarks/specs/summary.py BEFORE.jsonl AFTER.jsonl [AFTER2.jsonl ...]
"""
import json
import sys

sys.path.insert(0, __import__("os").path.dirname(__file__) + "/..")
from run_specs import family_group, fmt  # noqa: E402

before = {json.loads(l)["id"]: json.loads(l) for l in open(sys.argv[1])}
after = [json.loads(l) for p in sys.argv[2:] for l in open(p)]


def first(r):
    fp = r["first_plan"]
    return fp["first"] if fp["status"] == "satisfied" and fp["first"] is not None else float("inf")


groups = {}
for r in after:
    groups.setdefault(family_group(r["family"]), []).append(r)
groups["all"] = after
print("| family | members | feasible | before: < 2 s / < 10 s / worst | after: < 2 s / < 10 s / worst "
      "| after, CPU s: < 2 / worst | HiGHS native first plan < 2 s / any | infeasible: after proven |")
print("|---|---:|---:|---|---|---|---|---|")
for g, rs in groups.items():
    feas = [r for r in rs if r["verdict"] == "feasible"]
    b = sorted(first(before[r["id"]]) for r in feas if r["id"] in before)
    a = sorted(first(r) for r in feas)
    cpu = sorted(r["first_plan"]["cpu"] if first(r) < float("inf") else float("inf") for r in feas)
    h = [r.get("highs") for r in feas if r.get("highs")]
    hf = [x["first"] for x in h if x.get("first") is not None]
    inf_ = [r for r in rs if r["verdict"] == "infeasible"]
    proven = sum(r["first_plan"]["status"] == "infeasible" for r in inf_)
    cnt = lambda xs, t: sum(x < t for x in xs)
    w = lambda xs: fmt(xs[-1]) if xs and xs[-1] < float("inf") else ("none" if not xs else "no plan")
    print(f"| {g} | {len(rs)} | {len(feas)} | {cnt(b, 2)} / {cnt(b, 10)} / {w(b)} | "
          f"{cnt(a, 2)} / {cnt(a, 10)} / {w(a)} | {cnt(cpu, 2)} / {w(cpu)} | "
          f"{sum(x < 2 for x in hf)} / {len(hf)} of {len(h)} | {proven} of {len(inf_)} |")
