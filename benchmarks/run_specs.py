#!/usr/bin/env python3
"""The spec-family benchmark of issue 13 (benchmarks/specs/members.tsv, made by make_specs.py).

For every member: `vernacopter solve --first-plan` (first verified plan: its time, wall and
CPU seconds of the process), the default run (`--no-polish`, so that its cost is the MILP's L1
effort, comparable to the other solvers' objective; when it returns and why), and HiGHS
(native binary if given, else the npm WebAssembly build) and cbc on the very model the planner
builds (`--export-mps`), each with the same time limit; native HiGHS also once stopped at its
first incumbent, for its CPU seconds to it (with --no-final only that run). Ours' first plan
is timed in a run without exports (the model files come from a second run, whose CPU is kept
as cpu_with_exports). Writes one JSON
line per member to --out and prints the tables of benchmarks/README.md (--table-only FILE
[FILE2] prints them from saved results, FILE2 being the baseline to compare with).

usage: benchmarks/run_specs.py [--vernacopter BIN] [--time-limit S] [--highs BIN] [--no-others]
                               [--no-final] [--no-cbc] [--filter SUBSTRING]
                               [--exclude SUBSTRING] [--out FILE]
       benchmarks/run_specs.py --table-only AFTER.jsonl [BEFORE.jsonl]
"""
import argparse
import json
import os
import pathlib
import re
import shutil
import subprocess
import sys
import tempfile
import time

here = pathlib.Path(__file__).resolve().parent
root = here.parent


def run(cmd, timeout, cwd=None):
    """(stdout, wall seconds) of cmd."""
    t0 = time.monotonic()
    p = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                         cwd=cwd)
    try:
        out, _ = p.communicate(timeout=timeout)
    except subprocess.TimeoutExpired:
        p.kill()
        out, _ = p.communicate()
    wall = time.monotonic() - t0
    return out, wall  # CPU: the callers read RUSAGE_CHILDREN around it (runs are sequential)


def children_cpu():
    r = os.times()
    return r.children_user + r.children_system


def ours(binary, scene, spec, limit, extra):
    scen = str(here / "specs" / scene) if scene.endswith(".json") else scene
    c0 = children_cpu()
    out, wall = run([binary, "solve", "--scenario", scen, "--json", "--quiet",
                     "--time-limit", str(limit)] + extra + [spec], limit * 3 + 60)
    cpu = children_cpu() - c0
    try:
        d = json.loads(out[out.index("{"):])
    except ValueError:
        d = {"status": "crash", "message": out[-300:]}
    diag = d.get("diagnosis") or {}
    return {"status": d.get("status"), "first": d.get("first_plan_seconds"),
            "seconds": d.get("solve_seconds"), "wall": wall, "cpu": cpu,
            "effort": d.get("effort"), "robustness": d.get("robustness"),
            "binaries": d.get("binaries"), "gap": d.get("gap"),
            "last": d.get("last_improvement_seconds"), "stale": d.get("stopped_stale"),
            "culprits": diag.get("culprits"), "message": (d.get("message") or "")[:300]}


def highs_native(binary, mps, limit, extra_options=""):
    with tempfile.NamedTemporaryFile("w", suffix=".txt", delete=False) as f:
        f.write("threads = 1\nmip_rel_gap = 1e-4\n" + extra_options)
        opts = f.name
    c0 = children_cpu()
    out, wall = run([binary, "--model_file", mps, "--time_limit", str(limit),
                     "--options_file", opts], limit + 60, cwd=tempfile.gettempdir())  # its Highs.log
    cpu = children_cpu() - c0
    os.unlink(opts)
    first, digits = None, None
    for line in out.splitlines():
        f = line.split()
        if f and re.fullmatch(r"[A-Za-z]", f[0]):
            f = f[1:]
        if len(f) < 12 or not f[3].endswith("%") or not f[-1].endswith("s"):
            continue
        try:
            best, t = float(f[5]), float(f[-1][:-1])
        except ValueError:
            continue
        if best == best and abs(best) != float("inf"):
            first = t
            digits = len(f[-1][:-1].partition(".")[2])  # the log line's: 0.1 s
            break
    # 'Model status : X' in older builds, the solving report's 'Status  X' in 1.15
    m = re.search(r"Model status\s*:\s*(.+)", out) or re.search(r"^\s*Status\s+(\S.*)$", out, re.M)
    status = m.group(1).strip() if m else "?"
    m = re.search(r"Primal bound\s+(\S+)", out)
    obj = float(m.group(1)) if m and m.group(1) not in ("inf", "-inf") else None
    if status == "Solution limit reached" and first is not None:  # stopped at it: the report's
        m = re.search(r"^\s*Timing\s+([0-9.]+)", out, re.M)  # total, printed %.2f
        if m:
            first, digits = float(m.group(1)), len(m.group(1).partition(".")[2])
    # first_digits: the decimals HiGHS printed its time with (rounded, printf's %.*f)
    return {"status": status, "first": first, "first_digits": digits, "objective": obj,
            "wall": wall, "cpu": cpu}


def highs_first(binary, mps, limit):
    """HiGHS stopped at its first incumbent (the same one-thread search as highs_native's, so
    the same incumbent): its cpu, that of the whole process, is the counterpart of ours'
    --first-plan process CPU; its first, the solving report's total time."""
    return highs_native(binary, mps, limit, "mip_max_improving_sols = 1\n")


def highs_npm(lp, limit):
    out, wall = run(["node", str(here / "milp" / "highs_run.js"), lp, str(limit)], limit + 60)
    try:
        d = json.loads(out.strip().splitlines()[-1])
    except (ValueError, IndexError):
        return {"status": "error", "first": None, "objective": None, "wall": wall}
    return {"status": d.get("status"), "first": d.get("first_incumbent_seconds"),
            "objective": d.get("objective"), "wall": wall}


def cbc(mps, limit):
    out, wall = run(["cbc", mps, "sec", str(limit), "solve"], limit + 60)
    m = re.search(r"Result - ([A-Za-z ]+)", out)
    status = m.group(1).strip() if m else "?"
    if not m and "Pre-processing says infeasible" in out:  # no Result line then
        status = "infeasible (preprocessing)"  # or unbounded: the planning models are bounded
    m = re.search(r"(?:Objective value:|best objective)\s+([-0-9.e+]+)", out)
    obj = float(m.group(1)) if m and "No feasible solution" not in out else None
    if obj is not None and abs(obj) >= 1e49:
        obj = None
    m = re.search(r"Cbc00(?:12|04)I Integer solution of \S+ found .*?\(([0-9.]+) seconds\)", out)
    first = float(m.group(1)) if m else None
    return {"status": status, "first": first, "objective": obj, "wall": wall}


def members(filt):
    for line in (here / "specs" / "members.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        mid, scene, family, expect, spec = line.split("\t")
        if filt and filt not in mid:
            continue
        yield {"id": mid, "scene": scene, "family": family, "expect": expect, "spec": spec}


def verdict(r):
    """feasible / infeasible / unknown, from every solver of the run."""
    found = [r["first_plan"]["status"] == "satisfied", r.get("final", {}).get("status") == "satisfied"]
    for s in ("highs", "cbc"):
        o = r.get(s) or {}
        found.append(o.get("objective") is not None and "nfeas" not in str(o.get("status")))
    if any(found):
        return "feasible"
    proofs = [r["first_plan"]["status"] == "infeasible"]
    for s in ("highs", "cbc"):
        proofs.append("nfeasible" in str((r.get(s) or {}).get("status")))
    if any(proofs):
        return "infeasible"
    if r["first_plan"]["status"] == "invalid_spec":
        return "invalid"
    return "unknown"


def fmt(v, digits=3):
    if v is None:
        return "-"
    if isinstance(v, float):
        return f"{v:.{digits}g}"
    return str(v)


def family_group(f):
    for p in ("order", "dwell", "hover", "choice", "any_order", "door", "nested", "corpus",
              "translate", "altitude"):
        if f.startswith(p):
            return {"hover": "dwell", "any_order": "choice"}.get(p, p)
    return "infeasible" if f in ("deadline_short", "goal_in_obstacle") else f


def no_later(r):
    """(wall, CPU): is ours' first verified plan no later than HiGHS's first incumbent? Wall:
    the planner's first_plan_seconds against the time HiGHS reports, at HiGHS's resolution;
    CPU: our --first-plan process (without exports, since rows have cpu_with_exports) against
    a HiGHS process stopped at its first incumbent (None if not
    measured). A plan of ours and none of HiGHS within the limit counts as no later. None, None
    without a HiGHS run."""
    h, fp = r.get("highs"), r["first_plan"]
    if not h:
        return None, None
    if fp["status"] != "satisfied" or fp["first"] is None:
        return False, False
    if h.get("first") is None:
        return True, True
    cpu = h.get("first_cpu")
    # CPU seconds are whole 0.01 s ticks (os.times), differences of sums: 0.02 against
    # 0.019999999999996 is a tie, not a loss.
    by_cpu = round(fp["cpu"], 2) <= round(cpu, 2) if cpu is not None else None
    # Wall: HiGHS prints its time rounded to 0.01 s (the solving report; its log lines 0.1 s),
    # ours is to the microsecond. Both sides at the coarser resolution, ours rounded as HiGHS
    # rounds (%.2f): 0.004 against HiGHS's 0.00 is a tie, 0.006 a loss. Rows saved before
    # first_digits was recorded compare unrounded.
    digits = h.get("first_digits")
    ours_wall = float(f"{fp['first']:.{digits}f}") if digits is not None else fp["first"]
    return ours_wall <= h["first"], by_cpu


def tables(rows, before=None):
    bmap = {r["id"]: r for r in (before or [])}
    print("| member | verdict | ours first plan [s] (CPU) | ours status | default run: L1, returns at [s] "
          "| HiGHS first [s], L1 | cbc first [s], L1 |" + (" before: first [s] (CPU), status |" if before else ""))
    print("|---|---|---|---|---|---|---|" + ("---|" if before else ""))
    for r in rows:
        fp, fi = r["first_plan"], r.get("final") or {}
        h, c = r.get("highs") or {}, r.get("cbc") or {}
        line = (f"| {r['id']} | {r['verdict']} | {fmt(fp['first'])} ({fmt(fp['cpu'])}) | "
                f"{fp['status']} | {fmt(fi.get('effort'), 5)}, {fmt(fi.get('seconds'))} | "
                f"{fmt(h.get('first'))}, {fmt(h.get('objective'), 5)} | "
                f"{fmt(c.get('first'))}, {fmt(c.get('objective'), 5)} |")
        if before:
            b = bmap.get(r["id"])
            line += (f" {fmt(b['first_plan']['first'])} ({fmt(b['first_plan']['cpu'])}), "
                     f"{b['first_plan']['status']} |" if b else " - |")
        print(line)
    print()
    print("| family | members | feasible | first plan < 2 s / < 10 s / worst [s] | CPU s < 2 / worst "
          "| HiGHS first plan < 2 s / any | cbc any | infeasible: proven / culprits named / "
          "returned by 1.05 x limit | unknown | default run: before the limit / at it, the plan "
          "improving / at it, the gap shrinking / at it, stale (a late stop); median [s] | "
          "default run's L1 against HiGHS's: within 1 % or better / worse / HiGHS none | "
          "first plan no later than HiGHS's incumbent: k of n, wall / CPU |")
    print("|---|---:|---:|---|---|---|---|---|---|---|---|---|")
    groups = {}
    for r in rows:
        groups.setdefault(family_group(r["family"]), []).append(r)
    groups["all"] = rows
    inf = float("inf")
    for g, rs in groups.items():
        feas = [r for r in rs if r["verdict"] == "feasible"]
        ok = lambda r: r["first_plan"]["status"] == "satisfied" and r["first_plan"]["first"] is not None
        times = sorted(r["first_plan"]["first"] if ok(r) else inf for r in feas)
        cpus = sorted(r["first_plan"]["cpu"] if ok(r) else inf for r in feas)
        hf = [(r.get("highs") or {}).get("first") for r in feas]
        cbc_any = sum((r.get("cbc") or {}).get("objective") is not None for r in feas)
        inf_ = [r for r in rs if r["verdict"] == "infeasible"]
        proven = sum(r["first_plan"]["status"] == "infeasible" for r in inf_)
        named = sum(bool(r["first_plan"].get("culprits")) for r in inf_)
        within = sum(max(r["first_plan"]["wall"], (r.get("final") or {}).get("wall") or 0)
                     <= 1.05 * r["limit"] for r in inf_)
        unknown = [r["id"] for r in rs if r["verdict"] == "unknown"]
        # The default run: returned before the limit, or ran to it with a better plan in the last
        # third of the time or in the last stale_seconds (2 s; so not yet stale by the rule), or
        # ran to it although stale by the rule (what the rule is to prevent).
        fin = [dict(r["final"], limit=r["limit"]) for r in feas
               if (r.get("final") or {}).get("seconds") is not None]
        early = [f for f in fin if f["seconds"] < 0.95 * f["limit"]]
        late = [f for f in fin if f["seconds"] >= 0.95 * f["limit"]]
        fresh = lambda f: f.get("last") is not None and f["last"] > min(f["seconds"] / 1.5,
                                                                       f["seconds"] - 2)
        improving = sum(fresh(f) for f in late)
        # The rest: the rule not met because the gap still shrank by a tenth (stopped_stale
        # false), or met but its check came late (stopped_stale true at the limit).
        late_stale = sum(bool(f.get("stale")) for f in late if not fresh(f))
        med = sorted(f["seconds"] for f in fin)
        better = worse = none = 0
        for r in feas:
            ours_l1, h = (r.get("final") or {}).get("effort"), (r.get("highs") or {}).get("objective")
            if ours_l1 is None:
                continue
            if h is None:
                none += 1
            elif ours_l1 <= 1.01 * h + 1e-9:
                better += 1
            else:
                worse += 1
        nl = [no_later(r) for r in feas]
        count = lambda xs: f"{sum(xs)} of {len(xs)}" if None not in xs else "-"
        print(f"| {g} | {len(rs)} | {len(feas)} | {sum(t < 2 for t in times)} / "
              f"{sum(t < 10 for t in times)} / {fmt(times[-1]) if times else '-'} | "
              f"{sum(t < 2 for t in cpus)} / {fmt(cpus[-1]) if cpus else '-'} | "
              f"{sum(t is not None and t < 2 for t in hf)} / {sum(t is not None for t in hf)} | "
              f"{cbc_any} | {proven} / {named} / {within} of {len(inf_)} | "
              f"{', '.join(unknown) if unknown else '-'} | {len(early)} / {improving} / "
              f"{len(late) - improving - late_stale} / {late_stale}; "
              f"{fmt(med[len(med) // 2]) if med else '-'} | "
              f"{better} / {worse} / {none} | "
              f"{count([w for w, _ in nl])} / {count([c for _, c in nl])} |")
    print()
    print("HiGHS's first incumbent sooner than ours' first plan (wall [s] ours / HiGHS; "
          "CPU [s] ours / HiGHS, * where HiGHS is sooner):")
    for r in rows:
        w, c = no_later(r)
        if r["verdict"] == "feasible" and (w is False or c is False):
            fp, h = r["first_plan"], r["highs"]
            print(f"- {r['id']}: wall {fmt(fp['first'])} / {fmt(h.get('first'))}{'' if w else ' *'}; "
                  f"CPU {fmt(fp['cpu'])} / {fmt(h.get('first_cpu'))}{' *' if c is False else ''}")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--vernacopter", default=str(root / "build/release/tools/vernacopter"))
    ap.add_argument("--time-limit", type=float, default=10)
    ap.add_argument("--highs", default="/work/highs-src/build/bin/highs")
    ap.add_argument("--no-others", action="store_true", help="only the bundled solver")
    ap.add_argument("--no-final", action="store_true",
                    help="no default (improving) run; native HiGHS then stops at its first incumbent")
    ap.add_argument("--no-cbc", action="store_true", help="no cbc run (HiGHS still runs)")
    ap.add_argument("--filter", default="")
    ap.add_argument("--exclude", default=None, help="skip members whose id contains this")
    ap.add_argument("--out", default="specs_results.jsonl")
    ap.add_argument("--table-only", nargs="+")
    a = ap.parse_args()
    if a.table_only:
        load = lambda p: [json.loads(l) for l in open(p)]
        tables(load(a.table_only[0]), load(a.table_only[1]) if len(a.table_only) > 1 else None)
        return
    native = os.path.exists(a.highs)
    work = tempfile.mkdtemp()
    rows = []
    with open(a.out, "w") as out:
        for m in members(a.filter):
            if a.exclude and a.exclude in m["id"]:
                continue
            mps = os.path.join(work, "m.mps")
            lp = os.path.join(work, "m.lp")
            r = dict(m, limit=a.time_limit)
            # The first plan as a user asks for it, without exports: its wall and CPU seconds
            # are those compared (HiGHS's process writes no model either). The model for the
            # other solvers comes from a second run, whose CPU is kept as cpu_with_exports.
            r["first_plan"] = ours(a.vernacopter, m["scene"], m["spec"], a.time_limit,
                                   ["--first-plan"])
            exported = ours(a.vernacopter, m["scene"], m["spec"], a.time_limit,
                            ["--first-plan", "--export-mps", mps, "--export-lp", lp])
            r["first_plan"]["cpu_with_exports"] = exported["cpu"]
            if not a.no_final and r["first_plan"]["status"] not in ("invalid_spec", "crash"):
                r["final"] = ours(a.vernacopter, m["scene"], m["spec"], a.time_limit, ["--no-polish"])
            if not a.no_others and os.path.exists(mps):
                if native and a.no_final:  # no default run to compare L1 with: stop at the first
                    r["highs"] = dict(highs_first(a.highs, mps, a.time_limit), stopped_at_first=True)
                else:
                    r["highs"] = highs_native(a.highs, mps, a.time_limit) if native else highs_npm(lp, a.time_limit)
                    if native and r["highs"]["first"] is not None:
                        r["highs"]["first_cpu"] = highs_first(a.highs, mps, a.time_limit)["cpu"]
                if r["highs"].get("stopped_at_first") and r["highs"]["first"] is not None:
                    r["highs"]["first_cpu"] = r["highs"]["cpu"]
                r["highs"]["build"] = "native" if native else "npm"
                if not a.no_cbc and shutil.which("cbc"):
                    r["cbc"] = cbc(mps, a.time_limit)
            r["verdict"] = verdict(r)
            rows.append(r)
            out.write(json.dumps(r) + "\n")
            out.flush()
            fp = r["first_plan"]
            print(f"{m['id']}: {fp['status']} first {fmt(fp['first'])} s cpu {fmt(fp['cpu'])} "
                  f"verdict {r['verdict']}", file=sys.stderr)
            for f in (mps, lp):
                if os.path.exists(f):
                    os.unlink(f)
    shutil.rmtree(work, ignore_errors=True)
    tables(rows)


if __name__ == "__main__":
    main()
