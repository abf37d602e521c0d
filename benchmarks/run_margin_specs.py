#!/usr/bin/env python3
"""First plans with a margin (issue 29) on the spec families of benchmarks/specs/members.tsv:
`vernacopter solve --first-plan` at --margin 0 and at --margin M (default 0.05), the two runs of
a member one after the other, so that the ratio compares like with like. Per family: members
with a plan at 0, at M (and robustness >= M, by the JSON's independent check), those planned at
a smaller margin than M (the scene too tight: said so), the median and worst ratio of the
first-plan times (M over 0) and how many are within 1.5x, and the same ratio of the two
processes' CPU seconds (getrusage of the child). With --compare BIN2 each member is run by both
binaries, alternating which goes first, and a table is printed for each ("a", "b" in the rows).

usage: benchmarks/run_margin_specs.py [--vernacopter BIN] [--compare BIN2] [--margin M]
                                      [--time-limit S] [--filter SUBSTRING] [--out FILE]
       benchmarks/run_margin_specs.py --table-only FILE
"""
import argparse
import json
import pathlib
import statistics
import subprocess
import sys

here = pathlib.Path(__file__).resolve().parent
root = here.parent
sys.path.insert(0, str(here))
from run_specs import children_cpu, family_group  # noqa: E402  (the README's families)


def solve(binary, scene, spec, margin, limit):
    scen = str(here / "specs" / scene) if scene.endswith(".json") else scene
    c0 = children_cpu()
    p = subprocess.run([binary, "solve", "--scenario", scen, "--json", "--quiet", "--first-plan",
                        "--time-limit", str(limit), "--margin", str(margin), spec],
                       capture_output=True, text=True, timeout=limit * 3 + 60)
    cpu = children_cpu() - c0
    try:
        d = json.loads(p.stdout[p.stdout.index("{"):])
    except ValueError:
        d = {"status": "crash"}
    out = {k: d.get(k) for k in ("status", "robustness", "margin", "first_plan_seconds",
                                 "solve_seconds", "message")}
    out["cpu"] = cpu
    return out


def table(rows, margin, side=""):
    """The table of one binary: side "" (a single run), "a" or "b" (--compare)."""
    m0, mm = "m0" + side, "mm" + side
    fams = []
    for r in rows:
        if r["family"] not in fams:
            fams.append(r["family"])
    out = [f"| family | members | plan at 0 | plan at {margin} with robustness >= {margin} | "
           f"at a smaller margin (too tight) | first plan at {margin} / at 0: median, worst "
           f"| within 1.5x | CPU at {margin} / at 0: median, worst |",
           "|---|---:|---:|---:|---:|---|---:|---|"]

    def ratio(r, key):
        a, b = r[mm].get(key), r[m0].get(key)
        return None if a is None or b is None else a / max(1e-3, b)

    def med(xs):
        return f"{statistics.median(xs):.2f}, {max(xs):.2f}" if xs else "-"

    def line(name, rs):
        at0 = [r for r in rs if r[m0]["status"] == "satisfied"]
        atm = [r for r in at0 if r[mm]["status"] == "satisfied"
               and (r[mm]["robustness"] or -1) >= (r[mm]["margin"] or 0) - 1e-9]
        kept = [r for r in atm if (r[mm]["margin"] or 0) >= margin - 1e-12]
        smaller = len(atm) - len(kept)
        ratios = sorted((r[mm]["solve_seconds"] or 0) / max(1e-3, r[m0]["solve_seconds"] or 0)
                        for r in kept)
        cpus = sorted(x for x in (ratio(r, "cpu") for r in kept) if x is not None)
        within = sum(1 for x in ratios if x <= 1.5)
        out.append(f"| {name} | {len(rs)} | {len(at0)} | {len(kept)} | {smaller} | {med(ratios)} | "
                   f"{within} of {len(ratios)} | {med(cpus)} |")
    for f in fams:
        line(f, [r for r in rows if r["family"] == f])
    line("all", rows)
    return "\n".join(out)


def tables(rows, margin):
    if not (rows and "m0a" in rows[0]):
        return table(rows, margin)
    out = "\n\n".join(f"{name}: {rows[0]['binaries'][i]}\n\n" + table(rows, margin, side)
                      for i, (name, side) in enumerate((("a", "a"), ("b", "b"))))
    # The two binaries' first plans at M side by side, where both planned at M.
    both = [r for r in rows if all(r["mm" + x]["status"] == "satisfied"
                                   and (r["mm" + x]["margin"] or 0) >= margin - 1e-12
                                   for x in "ab")]
    if both:
        wall = [(r["mmb"]["solve_seconds"] or 0) / max(1e-3, r["mma"]["solve_seconds"] or 0)
                for r in both]
        cpu = [r["mmb"]["cpu"] / max(1e-3, r["mma"]["cpu"]) for r in both]
        out += (f"\n\nFirst plan at {margin}, b over a, {len(both)} members planned at it by "
                f"both: solve seconds median {statistics.median(wall):.2f} (worst "
                f"{max(wall):.2f}, best {min(wall):.2f}), CPU median {statistics.median(cpu):.2f} "
                f"(worst {max(cpu):.2f}, best {min(cpu):.2f})")
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vernacopter", default=str(root / "build/release/tools/vernacopter"))
    ap.add_argument("--compare", help="a second binary, run beside the first on every member")
    ap.add_argument("--margin", type=float, default=0.05)
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--filter", default="")
    ap.add_argument("--out", default="margin_specs.jsonl")
    ap.add_argument("--table-only")
    a = ap.parse_args()
    if a.table_only:
        rows = [json.loads(l) for l in open(a.table_only) if l.strip()]
        print(tables(rows, rows[0]["margin"] if rows else a.margin))
        return
    rows = []
    with open(a.out, "w") as f:
        n = 0
        for line in (here / "specs" / "members.tsv").read_text().splitlines():
            if line.startswith("#") or not line.strip():
                continue
            ident, scene, fam, expected, spec = line.split("\t")
            if a.filter not in ident:
                continue
            r = {"id": ident, "family": family_group(fam), "margin": a.margin}
            if a.compare:
                r["binaries"] = [a.vernacopter, a.compare]
                # alternate which binary goes first, so that neither always follows the other
                sides = (("a", a.vernacopter), ("b", a.compare))
                for side, binary in (sides if n % 2 == 0 else sides[::-1]):
                    r["m0" + side] = solve(binary, scene, spec, 0, a.time_limit)
                    r["mm" + side] = solve(binary, scene, spec, a.margin, a.time_limit)
            else:
                r["m0"] = solve(a.vernacopter, scene, spec, 0, a.time_limit)
                r["mm"] = solve(a.vernacopter, scene, spec, a.margin, a.time_limit)
            n += 1
            rows.append(r)
            f.write(json.dumps(r) + "\n")
            f.flush()
    print(tables(rows, a.margin))


if __name__ == "__main__":
    main()
