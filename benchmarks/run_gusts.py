#!/usr/bin/env python3
"""The gust suite of issue 29: flights of planned paths under random gusts and sensor noise,
open loop at margin 0 (the plan grazes its boxes), open loop at --margin auto (the tracking
error the calibration flights measured) and closed loop with --replan (--margin auto, the rest
of the plan re-solved in the air: sim/replan.hpp), side by side in one run.

Scenes: both paper scenes with their GPT-4o specs (tests/data/specs) and the depot
(benchmarks/specs/depot.json) with its key/door member (door_order of members.tsv). Per scene,
disturbance level and seed: `vernacopter simulate --first-plan --gusts RATE,SPEED --noise S
--seed K --margin M`; M is 0, then auto (calibrated once per scene and level into a cache file
of this run, --cache), then `replan`: `--margin auto --replan`; `replan0` (not in the default
list) is `--margin 0 --replan`: the grazing plan, replanned in the air at the calibrated margin. Per row: flights with flown
robustness >= 0 (the flight satisfies the spec), within the 0.1 m box tolerance (flown
robustness >= -0.1), flown collisions, the plan's margin, the median and largest plan time (the
simulate command's solve_seconds of the first plan, the calibration excluded and the margin
search included), and for --replan the replans (taken, too late for their deadline) and the
median and 95th percentile of the replans' wall-clock planner time. The replan times of each
scene, over all its replans, are printed below the table.

--jobs N flies N flights at once (each scene and level's first --margin auto flight alone
first, so that the calibration is written to the cache once; the rows are then written as the
flights end). Wall-clock plan and replan times then include the waits for a core.

usage: benchmarks/run_gusts.py [--vernacopter BIN] [--seeds N] [--levels mild,moderate,strong]
                               [--time-limit S] [--margins 0,auto,replan] [--jobs N]
                               [--scenes reach_avoid,treasure_hunt,depot] [--out FILE]
       benchmarks/run_gusts.py --table-only FILE
"""
import argparse
import concurrent.futures
import json
import os
import pathlib
import statistics
import subprocess
import sys
import tempfile
import time

here = pathlib.Path(__file__).resolve().parent
root = here.parent

# Random horizontal gusts (rate per second, peak m/s) and sensor noise (m, m/s std. dev.).
LEVELS = {
    "mild": ("0.2,2", "0.002"),
    "moderate": ("0.3,5", "0.005"),
    "strong": ("0.5,8", "0.01"),
}


def scenes():
    members = {}
    for line in (here / "specs" / "members.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        ident, scene, family, expected, spec = line.split("\t")
        members[ident] = (scene, spec)
    depot_scene, depot_spec = members["depot/door_order"]
    return {
        "reach_avoid": ("reach_avoid", (root / "tests/data/specs/reach_avoid_gpt4o.txt").read_text()),
        "treasure_hunt": ("treasure_hunt",
                          (root / "tests/data/specs/treasure_hunt_gpt4o.txt").read_text()),
        "depot": (str(here / "specs" / depot_scene), depot_spec),
    }


def fly(binary, scene, spec, level, seed, margin, cache, limit):
    gusts, noise = LEVELS[level]
    cmd = [binary, "simulate", "--scenario", scene, "--json", "--quiet", "--first-plan",
           "--time-limit", str(limit), "--gusts", gusts, "--noise", noise, "--seed", str(seed),
           "--margin-cache", cache]
    cmd += {"replan": ["--margin", "auto", "--replan"],
            "replan0": ["--margin", "0", "--replan"]}.get(margin, ["--margin", margin])
    cmd.append(spec)
    t0 = time.monotonic()
    p = subprocess.run(cmd, capture_output=True, text=True, timeout=600)
    wall = time.monotonic() - t0
    try:
        d = json.loads(p.stdout[p.stdout.index("{"):])
    except ValueError:
        d = {"status": "crash", "message": (p.stdout + p.stderr)[-300:]}
    d["exit"] = p.returncode
    d["wall"] = wall
    return d


def percentile(xs, q):
    """The q-quantile of xs, linear between order statistics (numpy's default)."""
    xs = sorted(xs)
    if not xs:
        return float("nan")
    i = q * (len(xs) - 1)
    lo = int(i)
    hi = min(lo + 1, len(xs) - 1)
    return xs[lo] + (i - lo) * (xs[hi] - xs[lo])


def replan_times(rows):
    return [r["seconds"] for row in rows for r in (row.get("replans") or [])]


def table(rows):
    out = ["| scene | level (gusts rate,m/s; noise) | margin | flights | flown rho >= 0 | "
           "within 0.1 m | flown collisions | plan margin [m] | plan time median / max [s] | "
           "replans (taken, late) | replan time median / p95 [ms] |",
           "|---|---|---|---:|---:|---:|---:|---|---|---|---|"]
    keys = []
    for r in rows:
        k = (r["scene"], r["level"], r["margin_option"])
        if k not in keys:
            keys.append(k)
    # Scenes as they first come, levels mild to strong, the margins in the suite's order.
    scene_order = list(dict.fromkeys(r["scene"] for r in rows))
    modes = ["0", "auto", "replan", "replan0"]
    keys.sort(key=lambda k: (scene_order.index(k[0]), list(LEVELS).index(k[1]),
                             modes.index(k[2]) if k[2] in modes else len(modes), k[2]))
    for k in keys:
        rs = [r for r in rows if (r["scene"], r["level"], r["margin_option"]) == k]
        flown = [r for r in rs if r.get("flown_robustness") is not None]
        ok = sum(1 for r in flown if r["flown_robustness"] >= 0)
        allow = sum(1 for r in flown if r["flown_robustness"] >= -0.1)
        coll = sum(1 for r in flown if not r.get("flown_collision_free", False))
        margins = sorted({round(r.get("margin") or 0, 4) for r in rs})
        times = [r.get("solve_seconds", 0) for r in rs]
        gusts, noise = LEVELS[k[1]]
        n = len(rs)
        pct = lambda x: f"{x} ({100.0 * x / n:.0f} %)" if n else "-"
        reps = [e for r in rs for e in (r.get("replans") or [])]
        rt = replan_times(rs)
        replans = "-" if not k[2].startswith("replan") else (
            f"{len(reps)} ({sum(e['taken'] for e in reps)}, {sum(e['late'] for e in reps)})")
        rtime = "-" if not rt else (f"{1000 * percentile(rt, 0.5):.0f} / "
                                    f"{1000 * percentile(rt, 0.95):.0f}")
        out.append(f"| {k[0]} | {k[1]} ({gusts}; {noise}) | {k[2]} | {n} "
                   f"({n - len(flown)} unflown) | {pct(ok)} | {pct(allow)} | {coll} | "
                   f"{', '.join(str(m) for m in margins)} | "
                   f"{statistics.median(times):.2f} / {max(times):.2f} | {replans} | {rtime} |")
    out.append("")
    for scene in dict.fromkeys(r["scene"] for r in rows):
        rs = [r for r in rows if r["scene"] == scene]
        rt = replan_times(rs)
        if rt:
            # The planner thread's CPU time (sim/replan.hpp), where the binary records it: the
            # replans' own work, without the waits for a core that wall clock counts.
            cpu = [e["cpu_seconds"] for r in rs for e in (r.get("replans") or [])
                   if e.get("cpu_seconds") is not None]
            out.append(f"- {scene}: {len(rt)} replans, planner time median "
                       f"{1000 * percentile(rt, 0.5):.1f} ms, 95th percentile "
                       f"{1000 * percentile(rt, 0.95):.1f} ms, max {1000 * max(rt):.1f} ms"
                       + (f"; CPU median {1000 * percentile(cpu, 0.5):.1f} ms, 95th percentile "
                          f"{1000 * percentile(cpu, 0.95):.1f} ms" if cpu else ""))
    return "\n".join(out)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vernacopter", default=str(root / "build/release/tools/vernacopter"))
    ap.add_argument("--seeds", type=int, default=50)
    ap.add_argument("--levels", default="mild,moderate,strong")
    ap.add_argument("--scenes", default="reach_avoid,treasure_hunt,depot")
    ap.add_argument("--margins", default="0,auto,replan")
    ap.add_argument("--time-limit", type=float, default=30, help="simulate's --time-limit")
    ap.add_argument("--out", default="gusts.jsonl")
    ap.add_argument("--cache", default=None, help="the --margin-cache file (default: a new one)")
    ap.add_argument("--jobs", type=int, default=1, help="flights at once")
    ap.add_argument("--table-only", metavar="FILE")
    a = ap.parse_args()
    if a.table_only:
        rows = [json.loads(l) for l in open(a.table_only) if l.strip()]
        print(table(rows))
        return
    cache = a.cache or os.path.join(tempfile.mkdtemp(prefix="gusts-"), "margins.json")
    sc = scenes()
    rows = []
    t0 = time.monotonic()
    margins = a.margins.split(",")
    tasks = [(name, level, seed, margin) for name in a.scenes.split(",")
             for level in a.levels.split(",") for seed in range(1, a.seeds + 1)
             for margin in margins]  # side by side, seed by seed
    # The first flight of each scene and level that calibrates, flown before the others.
    first = {}
    for t in tasks:
        if t[3] in ("auto", "replan", "replan0"):
            first.setdefault(t[:2], t)

    def one(t):
        name, level, seed, margin = t
        scene, spec = sc[name]
        d = fly(a.vernacopter, scene, spec, level, seed, margin, cache, a.time_limit)
        row = {"scene": name, "level": level, "seed": seed, "margin_option": margin}
        for k in ("status", "message", "robustness", "margin", "margin_auto",
                  "flown_robustness", "flown_collision_free",
                  "flight_satisfies_spec", "within_allowance", "max_tracking_error",
                  "solve_seconds", "exit", "wall", "replans",
                  "replans_taken", "replans_late", "replan_margin", "broken_promises"):
            row[k] = d.get(k)
        return row

    with open(a.out, "w") as f:
        def record(row):
            rows.append(row)
            f.write(json.dumps(row) + "\n")
            f.flush()
            if len(rows) % 50 == 0:
                print(f"{len(rows)} of {len(tasks)} flights at {time.monotonic() - t0:.0f} s",
                      file=sys.stderr)
        for t in first.values():
            record(one(t))
        rest = [t for t in tasks if t not in first.values()]
        with concurrent.futures.ThreadPoolExecutor(max(1, a.jobs)) as pool:
            for row in pool.map(one, rest):
                record(row)
        print(f"done at {time.monotonic() - t0:.0f} s", file=sys.stderr)
    key = {t: i for i, t in enumerate(tasks)}
    rows.sort(key=lambda r: key[(r["scene"], r["level"], r["seed"], r["margin_option"])])
    print(f"calibration cache: {cache}", file=sys.stderr)
    print(table(rows))


if __name__ == "__main__":
    main()
