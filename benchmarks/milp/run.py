#!/usr/bin/env python3
"""Runs the MILP benchmark set through several solvers, one solve at a time, and prints a table.

Solvers: ours (`vernacopter milp --json`), cbc, glpsol, HiGHS (highs_run.js on the npm package).
For each solve: status, objective, time to the first incumbent (from each solver's own report
or log, timestamped as the log streams), time to a proven optimum, wall time. run.sh prepares
the models and the programs; see its header for the options.
"""
import argparse
import json
import math
import os
import re
import subprocess
import sys
import tempfile
import time

HERE = os.path.dirname(os.path.abspath(__file__))


def stream(cmd, timeout):
    """Runs cmd, returns (exit code or None if killed, [(seconds since start, line)], wall)."""
    t0 = time.monotonic()
    lines = []
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True,
                            errors="replace")
    killed = False
    try:
        for line in proc.stdout:
            lines.append((time.monotonic() - t0, line.rstrip("\n")))
            if time.monotonic() - t0 > timeout:
                proc.kill()
                killed = True
                break
        proc.wait(timeout=max(1.0, timeout - (time.monotonic() - t0)))
    except subprocess.TimeoutExpired:
        proc.kill()
        proc.wait()
        killed = True
    return (None if killed else proc.returncode), lines, time.monotonic() - t0


def answer(status="error", objective=None, first=None, optimal=None, wall=None, note="",
           bound=None, root=None):
    """One solve's outcome. bound: the solver's final dual bound (the objective when optimal);
    root: its bound at the end of the root node's cut loop, where its log gives one."""
    if status == "optimal" and bound is None:
        bound = objective
    return {"status": status, "objective": objective, "first": first, "optimal": optimal,
            "wall": wall, "note": note, "bound": bound, "root": root}


def gap(r):
    """Relative gap |objective − bound| / |objective|, the same formula for every solver."""
    if r["objective"] is None or r["bound"] is None:
        return None
    if not (math.isfinite(r["objective"]) and math.isfinite(r["bound"])):
        return None
    return abs(r["objective"] - r["bound"]) / max(1e-9, abs(r["objective"]))


OURS_ROOT = re.compile(r"^cuts: .*; root bound \S+ -> (\S+)$")


def run_ours(tool, model, limit):
    rc, lines, wall = stream([tool, "milp", model + ".mps", "--json", "--verbose", "--time-limit",
                              str(limit)], limit * 2 + 30)
    root = last_number(lines, OURS_ROOT)
    for _, l in reversed(lines):
        if l.startswith("{"):
            j = json.loads(l)
            st = j["status"]
            return answer(st, j.get("objective"), j.get("first_incumbent_seconds"),
                          j.get("seconds") if st == "optimal" else None, wall,
                          j.get("message", "") if st not in ("optimal", "feasible") else "",
                          j.get("bound"), root)
    if rc is None:
        return answer("killed", wall=wall, note="no answer within the grace time")
    return answer("error", wall=wall, note="exit %s, no JSON" % rc)


CBC_INCUMBENT = re.compile(r"Cbc00(04|12)I|Cbc0038I.*[Ss]olution found|Cbc0045I")
CBC_SECONDS = re.compile(r"\(([\d.]+) seconds\)")
CBC_BOUND = re.compile(r"best possible (\S+?)\)?[ ,]")
# glpsol progress: "+ ITER: >>>>> OBJ >= BOUND GAP (..)" or "+ ITER: mip = OBJ >= BOUND".
CBC_ROOT = re.compile(r"Cbc0013I At root node, .* to (\S+) in")
GLPSOL_BOUND = re.compile(r">=\s+(-?[\d.]+e[-+]\d+)")


def last_number(lines, pattern):
    """The number in the last log line that matches pattern (its first group), or None."""
    found = None
    for _, l in lines:
        m = pattern.search(l)
        if m:
            found = float(m.group(1))
    return found


def run_cbc(cbc, model, limit, scratch):
    sol = os.path.join(scratch, "cbc.sol")
    if os.path.exists(sol):
        os.remove(sol)
    # cbc's -sec counts CPU seconds unless told otherwise; the others count wall-clock time.
    rc, lines, wall = stream(["stdbuf", "-oL", cbc, model + ".mps", "-timeMode", "elapsed", "-sec",
                              str(limit), "-solve", "-solu", sol], limit * 2 + 30)
    first = None
    for t, l in lines:
        if CBC_INCUMBENT.search(l):
            m = CBC_SECONDS.search(l)
            first = float(m.group(1)) if m else t
            break
    if rc is None:
        return answer("killed", wall=wall, note="no answer within twice the limit + 30 s")
    if not os.path.exists(sol):
        return answer("error", wall=wall, note="exit %s, no solution file" % rc)
    with open(sol) as f:
        head = f.readline().strip()
    m = re.search(r"objective value\s+(\S+)", head)
    obj = float(m.group(1)) if m else None
    root = last_number(lines, CBC_ROOT)
    if head.startswith("Optimal"):
        return answer("optimal", obj, first if first is not None else wall, wall, wall,
                      root=root)
    if "nfeasible" in head:
        return answer("infeasible", wall=wall)
    if head.startswith("Unbounded"):
        return answer("unbounded", wall=wall)
    if head.startswith("Stopped"):
        if first is not None:
            return answer("feasible", obj, first, None, wall, bound=last_number(lines, CBC_BOUND),
                          root=root)
        return answer("limit", wall=wall, root=root)
    return answer("error", wall=wall, note=head)


def run_glpsol(glpsol, model, limit, scratch):
    raw = os.path.join(scratch, "glp.raw")
    if os.path.exists(raw):
        os.remove(raw)
    rc, lines, wall = stream(["stdbuf", "-oL", glpsol, "--freemps", model + ".mps", "--tmlim",
                              str(int(math.ceil(limit))), "-w", raw], limit * 2 + 30)
    if rc is None:
        return answer("killed", wall=wall, note="no answer within twice the limit + 30 s")
    text = "\n".join(l for _, l in lines)
    first = next((t for t, l in lines if ">>>>>" in l), None)
    if "NO PRIMAL FEASIBLE SOLUTION" in text or "NO INTEGER FEASIBLE SOLUTION" in text:
        return answer("infeasible", wall=wall)
    if "UNBOUNDED" in text or "NO DUAL FEASIBLE SOLUTION" in text:
        return answer("unbounded", wall=wall)
    stat, obj = None, None
    if os.path.exists(raw):
        with open(raw) as f:
            for l in f:
                p = l.split()
                if len(p) >= 6 and p[0] == "s" and p[1] == "mip":
                    stat, obj = p[4], float(p[5])
                elif len(p) >= 7 and p[0] == "s" and p[1] == "bas":
                    stat, obj = ("o" if p[4] == "f" and p[5] == "f" else "u"), float(p[6])
    if stat == "o":
        return answer("optimal", obj, first if first is not None else wall, wall, wall)
    if stat == "f":
        return answer("feasible", obj, first, None, wall, bound=last_number(lines, GLPSOL_BOUND))
    if stat == "n":
        return answer("infeasible", wall=wall)
    if "TIME LIMIT EXCEEDED" in text:
        return answer("limit", wall=wall)
    return answer("error", wall=wall, note="exit %s" % rc)


def run_highs(model, limit):
    rc, lines, wall = stream(["node", os.path.join(HERE, "highs_run.js"), model + ".lp",
                              str(limit)], limit * 2 + 60)
    for _, l in reversed(lines):
        if l.startswith("{"):
            j = json.loads(l)
            st = j["status"]
            return answer(st, j.get("objective"), j.get("first_incumbent_seconds"),
                          j.get("seconds") if st == "optimal" else None, wall, j.get("message", ""),
                          j.get("bound"))
    if rc is None:
        return answer("killed", wall=wall, note="no answer within the grace time")
    return answer("error", wall=wall, note="exit %s, no JSON" % rc)


def fmt(v, digits=6):
    if v is None or (isinstance(v, float) and not math.isfinite(v)):
        return "-"
    if isinstance(v, float):
        return "%.*g" % (digits, v)
    return str(v)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--models", required=True, help="directory with NAME.mps/NAME.lp and models.txt")
    ap.add_argument("--tool", required=True, help="the vernacopter program")
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--solvers", default="ours,cbc,glpsol,highs")
    ap.add_argument("--json", help="also write all answers to this file")
    a = ap.parse_args()

    with open(os.path.join(a.models, "models.txt")) as f:
        models = [l.split()[0] for l in f if l.strip()]
    sizes = {}
    with open(os.path.join(a.models, "models.txt")) as f:
        for l in f:
            p = l.split()
            if p:
                sizes[p[0]] = " ".join(p[1:])
    solvers = [s for s in a.solvers.split(",") if s]
    results = {}
    with tempfile.TemporaryDirectory() as scratch:
        for name in models:
            base = os.path.join(a.models, name)
            for s in solvers:
                print("... %s / %s" % (name, s), file=sys.stderr, flush=True)
                if s == "ours":
                    r = run_ours(a.tool, base, a.time_limit)
                elif s == "cbc":
                    r = run_cbc("cbc", base, a.time_limit, scratch)
                elif s == "glpsol":
                    r = run_glpsol("glpsol", base, a.time_limit, scratch)
                elif s == "highs":
                    r = run_highs(base, a.time_limit)
                else:
                    sys.exit("unknown solver " + s)
                results[(name, s)] = r

    print("time limit %g s per solve; times in seconds (wall clock); '!' marks an objective"
          " that differs from the best proven optimum by more than 1e-6 relative" % a.time_limit)
    print()
    print("| model | size (rows x cols, ints) | solver | status | objective | root bound | bound |"
          " gap | first incumbent | optimal | wall |")
    print("|---|---|---|---|---|---|---|---|---|---|---|")
    for name in models:
        opt = [results[(name, s)]["objective"] for s in solvers
               if results[(name, s)]["status"] == "optimal"
               and results[(name, s)]["objective"] is not None]
        ref = opt[0] if opt else None
        for s in solvers:
            r = results[(name, s)]
            obj = fmt(r["objective"], 10)
            if (ref is not None and r["objective"] is not None and r["status"] == "optimal" and
                    abs(r["objective"] - ref) > 1e-6 * max(1.0, abs(ref))):
                obj += " !"
            status = r["status"] + (" (%s)" % r["note"][:60] if r["note"] else "")
            g = gap(r)
            print("| %s | %s | %s | %s | %s | %s | %s | %s | %s | %s | %s |" % (
                name, sizes.get(name, ""), s, status, obj, fmt(r.get("root"), 6),
                fmt(r["bound"], 6),
                "-" if g is None else "%.1f%%" % (100 * g), fmt(r["first"], 3),
                fmt(r["optimal"], 3), fmt(r["wall"], 3)))
    if a.json:
        with open(a.json, "w") as f:
            json.dump([dict(model=k[0], solver=k[1], **v) for k, v in results.items()], f,
                      indent=1)


if __name__ == "__main__":
    main()
