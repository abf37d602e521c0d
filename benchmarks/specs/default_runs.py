#!/usr/bin/env python3
"""The default runs of two run_specs.py results side by side: per family, how many of the feasible
members (verdict from AFTER, which has HiGHS and cbc) returned before the limit, the median
return time, and the default run's L1 effort against the earlier run's, HiGHS's and cbc's at the
same limit (better or worse by more than 1 %).

usage: benchmarks/specs/default_runs.py AFTER.jsonl BEFORE.jsonl [BEFORE2.jsonl ...]
"""
import json
import os
import statistics
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..'))
from run_specs import family_group
after = [json.loads(l) for l in open(sys.argv[1])]
before = {}
for p in sys.argv[2:]:
    for l in open(p):
        r = json.loads(l); before[r['id']] = r
groups = {}
for r in after:
    groups.setdefault(family_group(r['family']), []).append(r)
groups['all'] = after
print("| family | feasible | default run returns before the limit: before / after | median [s]: before / after | L1 after against before: better by > 1 % / within 1 % / worse by > 1 % | L1 after against HiGHS at 10 s: better by > 1 % / within / worse / HiGHS none | against cbc: better / within / worse / cbc none |")
print("|---|---:|---|---|---|---|---|")
def cmp(a, b):
    if b is None: return 3
    if a < 0.99 * b: return 0
    if a <= 1.01 * b: return 1
    return 2
for g, rs in groups.items():
    feas = [r for r in rs if r['verdict'] == 'feasible' and (r.get('final') or {}).get('seconds') is not None]
    bt = [before[r['id']]['final']['seconds'] for r in feas if r['id'] in before and (before[r['id']].get('final') or {}).get('seconds') is not None]
    at = [r['final']['seconds'] for r in feas]
    eb = sum(t < 9.5 for t in bt); ea = sum(t < 9.5 for t in at)
    c1 = [0]*4; c2 = [0]*4; c3 = [0]*4
    for r in feas:
        a = r['final'].get('effort')
        if a is None: continue
        b = (before.get(r['id'], {}).get('final') or {}).get('effort')
        c1[cmp(a, b)] += 1
        c2[cmp(a, (r.get('highs') or {}).get('objective'))] += 1
        c3[cmp(a, (r.get('cbc') or {}).get('objective'))] += 1
    md = lambda xs: f"{statistics.median(xs):.2f}" if xs else '-'
    print(f"| {g} | {len(feas)} | {eb} of {len(bt)} / {ea} of {len(at)} | {md(bt)} / {md(at)} | {c1[0]} / {c1[1]} / {c1[2]} | {c2[0]} / {c2[1]} / {c2[2]} / {c2[3]} | {c3[0]} / {c3[1]} / {c3[2]} / {c3[3]} |")
