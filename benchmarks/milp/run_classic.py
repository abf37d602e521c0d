#!/usr/bin/env python3
"""Classic netlib/MIPLIB instances: the bundled solver against native HiGHS, side by side.

For each instance, one solve at a time: ours (`vernacopter milp --json --verbose`; its log's
`cuts:` line gives the root bound before and after the root cut loop) and HiGHS (one thread,
the same time limit and relative gap). Wall time as each solver reports it and the CPU time of
the process (getrusage of the child: steadier than wall time on a loaded machine), nodes,
status and objective; the last rows are the totals and the ratios ours / HiGHS. run_classic.sh
is the entry point (see its header).
"""
import argparse
import json
import os
import re
import resource
import subprocess
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from run import fmt  # noqa: E402  (the table's number format, shared with run.py)

DEFAULT = ("afiro adlittle blending avgas sctest scrs8 shell standata stair israel e226 25fv47 "
           "egout flugpl gt2 lseu rgn bell5 dcmulti p0548 gesa2 infeasible-mip0 "
           "infeasible-mip1").split()


def timed(cmd, timeout, cwd=None):
    """Runs cmd; returns (exit code, stdout, stderr, CPU seconds of the child)."""
    before = resource.getrusage(resource.RUSAGE_CHILDREN)
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout, errors="replace",
                           cwd=cwd)
        rc, out, err = p.returncode, p.stdout, p.stderr
    except subprocess.TimeoutExpired as e:
        rc, out, err = None, e.stdout or "", e.stderr or ""
        if isinstance(out, bytes):
            out, err = out.decode(errors="replace"), (err or b"").decode(errors="replace")
    after = resource.getrusage(resource.RUSAGE_CHILDREN)
    cpu = (after.ru_utime - before.ru_utime) + (after.ru_stime - before.ru_stime)
    return rc, out, err, cpu


CUTS = re.compile(r"^cuts: (.*); root bound (\S+) -> (\S+)$", re.M)


def run_ours(tool, path, limit, gap, cuts):
    cmd = [tool, "milp", path, "--json", "--verbose", "--time-limit", str(limit), "--gap",
           str(gap)]
    if cuts is not None:
        cmd += ["--cuts", cuts]
    rc, out, err, cpu = timed(cmd, 2 * limit + 30)
    r = {"cpu": cpu, "status": "killed" if rc is None else "error"}
    for line in reversed(out.splitlines()):
        if line.startswith("{"):
            j = json.loads(line)
            r.update(status=j["status"], objective=j.get("objective"), seconds=j.get("seconds"),
                     nodes=j.get("nodes"))
            break
    m = CUTS.search(err)
    if m:
        r.update(families=m.group(1), root_before=float(m.group(2)),
                 root_after=float(m.group(3)))
    return r


def run_highs(highs, path, limit, gap, scratch):
    opts = os.path.join(scratch, "highs.opt")
    with open(opts, "w") as f:
        f.write("threads = 1\nmip_rel_gap = %g\ntime_limit = %g\n" % (gap, limit))
    # (in the scratch directory: HiGHS writes Highs.log where it runs)
    rc, out, err, cpu = timed([highs, "--model_file", os.path.abspath(path), "--options_file",
                               opts], 2 * limit + 30, cwd=scratch)
    r = {"cpu": cpu, "status": "killed" if rc is None else "error"}
    text = out + err
    # LP answers: "Model status : X", "Objective value : X", "HiGHS run time : X"; MIP answers:
    # a solving report with "Status X", "Primal bound X", "Dual bound X", "Timing X", "Nodes X".
    m = re.search(r"^\s*(?:Model status\s*:|Status)\s+(.+)$", text, re.M)
    if m:
        s = m.group(1).strip().lower()
        r["status"] = ("optimal" if s == "optimal" else "infeasible" if s == "infeasible" else
                       "feasible" if "time limit" in s else s)
    for key, pat in (("objective", r"Objective value\s*:\s*(\S+)"),
                     ("objective", r"^\s*Primal bound\s+(\S+)"),
                     ("bound", r"^\s*Dual bound\s+(\S+)"),
                     ("seconds", r"HiGHS run time\s*:\s*(\S+)"),
                     ("seconds", r"^\s*Timing\s+(\S+)")):
        m = re.search(pat, text, re.M)
        if m:
            try:
                v = float(m.group(1))
                if v == v and abs(v) != float("inf"):
                    r[key] = v
            except ValueError:
                pass
    m = re.search(r"^\s*Nodes\s+(\d+)", text, re.M)
    if m:
        r["nodes"] = int(m.group(1))
    return r


def num(v, digits=4):
    return fmt(v, digits)


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("folder")
    ap.add_argument("--tool", required=True)
    ap.add_argument("--highs", required=True)
    ap.add_argument("--time-limit", type=float, default=60)
    ap.add_argument("--gap", type=float, default=1e-4)
    ap.add_argument("--cuts", help="passed to `vernacopter milp --cuts` (default: its default)")
    ap.add_argument("--instances", help="comma-separated names (default: the classic 23)")
    ap.add_argument("--json", help="also write the answers to this file")
    a = ap.parse_args()
    names = a.instances.split(",") if a.instances else DEFAULT
    rows = []
    with tempfile.TemporaryDirectory() as scratch:
        for name in names:
            path = os.path.join(a.folder, name + ".mps")
            if not os.path.exists(path):
                continue
            ours = run_ours(a.tool, path, a.time_limit, a.gap, a.cuts)
            highs = run_highs(a.highs, path, a.time_limit, a.gap, scratch)
            rows.append((name, ours, highs))
    print("| instance | ours: status, objective | time s | CPU s | nodes | root bound: LP -> "
          "after cuts | cuts | HiGHS: status, objective | time s | CPU s | nodes | ratio time "
          "| ratio CPU |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|---|")
    tot = {"ot": 0.0, "oc": 0.0, "ht": 0.0, "hc": 0.0}
    agree = True
    for name, o, h in rows:
        ot, ht = o.get("seconds") or 0.0, h.get("seconds") or 0.0
        tot["ot"] += ot
        tot["oc"] += o["cpu"]
        tot["ht"] += ht
        tot["hc"] += h["cpu"]
        same = o["status"] == h["status"] and (
            o.get("objective") is None or h.get("objective") is None or
            abs(o["objective"] - h["objective"]) <= 2 * a.gap * max(1.0, abs(h["objective"])))
        agree = agree and same
        root = "-"
        if "root_before" in o:
            root = "%s -> %s" % (num(o["root_before"], 8), num(o["root_after"], 8))
        print("| %s | %s %s%s | %s | %s | %s | %s | %s | %s %s | %s | %s | %s | %s | %s |" % (
            name, o["status"], num(o.get("objective"), 9), "" if same else " (differs)",
            num(ot, 3), num(o["cpu"], 3), num(o.get("nodes")), root,
            o.get("families", "-").replace("cuts: ", ""), h["status"],
            num(h.get("objective"), 9), num(ht, 3), num(h["cpu"], 3), num(h.get("nodes")),
            num(ot / ht, 3) if ht > 0 else "-", num(o["cpu"] / h["cpu"], 3) if h["cpu"] > 0
            else "-"))
    print("| total (%d) | %s | %s | %s | | | | | %s | %s | | %s | %s |" % (
        len(rows), "all agree with HiGHS" if agree else "STATUS OR OPTIMUM DIFFERS",
        num(tot["ot"], 4), num(tot["oc"], 4), num(tot["ht"], 4), num(tot["hc"], 4),
        num(tot["ot"] / tot["ht"], 3) if tot["ht"] > 0 else "-",
        num(tot["oc"] / tot["hc"], 3) if tot["hc"] > 0 else "-"))
    if a.json:
        with open(a.json, "w") as f:
            json.dump([{"instance": n, "ours": o, "highs": h} for n, o, h in rows], f, indent=1)


if __name__ == "__main__":
    main()
