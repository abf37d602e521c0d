#!/usr/bin/env python3
"""Issue 28's benchmark: the ranked relaxations of specs that have no plan.

Two sets, each run one at a time with the default time limit (10 s):
  specs  the infeasible members of benchmarks/specs/members.tsv (the 18 our planner proved
         infeasible in issue 13's runs, and the two door_forbids members it leaves undecided),
         through `vernacopter solve --json --quiet`;
  words  benchmarks/relax/commands.tsv: impossible commands in words (deadlines too short,
         dwells too long, contradictory altitude limits, a goal inside an obstacle), through
         `vernacopter plan --backend offline --one-shot TEXT --json --quiet`.

Per member: the status of the task as given, the number of verified offers, the first
offer's kind and words (for a command, also in the command's own words when the offer moves a
time it said: translate/reword.hpp), whether the search was complete (no offer and complete: a proof that
none of the kinds exists), the time to the first offer from the start of the command (the
planner's proof and diagnosis, then the relaxation search up to its first offer) and from the
start of the search, and the wall time of the process.

usage: run_relax.py [--tool build/release/tools/vernacopter] [--time-limit 10]
                    [--set specs|words|all] [--out FILE.jsonl] [--table-only FILE.jsonl]
"""
import argparse
import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

here = pathlib.Path(__file__).resolve().parent

# The members our planner proves infeasible (issue 13's runs), then the two it leaves undecided.
INFEASIBLE = [
    "reach_avoid/order2", "reach_avoid/order2_deadline", "reach_avoid/order3",
    "reach_avoid/order3_deadline", "reach_avoid/dwell10", "reach_avoid/choice",
    "reach_avoid/altitude", "reach_avoid/nested", "reach_avoid/nested_stay",
    "reach_avoid/deadline_short", "reach_avoid/goal_in_obstacle", "treasure_hunt/nested",
    "treasure_hunt/deadline_short", "treasure_hunt/goal_in_obstacle", "depot/deadline_short",
    "depot/goal_in_obstacle", "treasure_hunt/corpus4", "treasure_hunt/corpus6",
]
UNDECIDED = ["treasure_hunt/door_forbids", "depot/door_forbids"]


def members():
    rows = {}
    for line in (here / "specs" / "members.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        mid, scene, _family, _expect, spec = line.split("\t")
        rows[mid] = (scene, spec)
    for mid in INFEASIBLE + UNDECIDED:
        scene, spec = rows[mid]
        scen = str(here / "specs" / scene) if scene.endswith(".json") else scene
        yield {"set": "specs" if mid in INFEASIBLE else "specs_undecided", "id": mid,
               "scenario": scen, "text": spec}


def commands():
    for line in (here / "relax" / "commands.tsv").read_text().splitlines():
        if line.startswith("#") or not line.strip():
            continue
        mid, scene, text, *spec = line.split("\t")
        yield {"set": "words", "id": mid, "scenario": scene, "text": text,
               "spec": spec[0] if spec else None}


def run(cmd, timeout):
    t0 = time.monotonic()
    try:
        p = subprocess.run(cmd, capture_output=True, text=True, timeout=timeout)
        out = p.stdout
    except subprocess.TimeoutExpired as e:
        out = e.stdout or ""
        if isinstance(out, bytes):
            out = out.decode(errors="replace")
    return out, time.monotonic() - t0


def measure(tool, m, limit):
    if m.get("spec"):
        # The words are refused by the offline translator (checked here): the spec a model
        # would write for them is planned instead.
        out, _ = run([tool, "plan", "--scenario", m["scenario"], "--backend", "offline",
                      "--json", "--quiet", "--one-shot", m["text"]], 60)
        refused = '"status": "no_spec"' in out or '"status":"no_spec"' in out
        r = measure(tool, dict(m, set="specs", text=m["spec"], spec=None), limit)
        r.update({"set": "words", "via": "spec (translator refused)" if refused else "spec"})
        return r
    if m["set"] == "words":
        cmd = [tool, "plan", "--scenario", m["scenario"], "--backend", "offline", "--json",
               "--quiet", "--time-limit", str(limit), "--one-shot", m["text"]]
    else:
        cmd = [tool, "solve", "--scenario", m["scenario"], "--json", "--quiet", "--time-limit",
               str(limit), m["text"]]
    out, wall = run(cmd, 3 * limit + 60)
    try:
        d = json.loads(out[out.index("{"):])
    except ValueError:
        d = {"status": "crash", "message": out[-300:]}
    offers = d.get("relaxations") or []
    first = d.get("first_offer_seconds")
    if m["set"] == "words":
        before = d.get("planner_seconds")  # the one attempt's planning, diagnosis included
        complete = d.get("relaxations_complete")
    else:
        before = d.get("solve_seconds")
        complete = d.get("relaxations_complete")
    return {"set": m["set"], "id": m["id"], "status": d.get("status"), "offers": len(offers),
            "first_kind": offers[0]["kind"] if offers else None,
            "first_offer": offers[0]["description"] if offers else None,
            "first_words": offers[0].get("words") if offers else None,
            "safety_first": offers[0]["safety"] if offers else None,
            # Issue 28's rule: no offer changes a safety rule while one without exists.
            "safety_mixed": any(o["safety"] for o in offers) and not all(o["safety"]
                                                                          for o in offers),
            "kinds": sorted({o["kind"] for o in offers}),
            "complete": complete, "first_offer_seconds": first,
            "to_first_offer": (before + first) if (first is not None and before is not None)
            else None, "planning_seconds": before, "wall": wall,
            "relaxations_seconds": d.get("relaxations_seconds"),
            # From the command's start to the search's end (a proof's time, for no offer).
            "to_end": (before + d["relaxations_seconds"]) if (
                before is not None and d.get("relaxations_seconds") is not None) else None,
            "limit": limit}


def proof(r):
    """No offer, and a search that covered every kind: a proof that none exists (a command the
    translator refused, say, has neither)."""
    return r["complete"] is True and r["status"] in ("infeasible", "limit")


def within(r):
    """An offer or a proof (complete, no offer), known (the search ended: what the person is
    shown) by the time limit from the command's start."""
    limit = r.get("limit", 10.0)
    if r["offers"] == 0 and not proof(r):
        return False
    return r.get("to_end") is not None and r["to_end"] <= limit


def table(rows):
    lines = ["| set | members | the task as given: infeasible / other | with a verified offer | "
             "none, proven / none, undecided | time to first offer from the command: median / "
             "worst [s] | from the search's start: median / worst [s] | the offers (or the proof) "
             "known, from the command: median / worst [s] | wall: worst [s] | "
             "a safety rule changed beside an offer without | first offer in the command's "
             "words | an offer or a proof within the limit |",
             "|---|---:|---|---:|---|---|---|---|---:|---:|---:|---:|"]
    for name in ("specs", "specs_undecided", "words", "all"):
        rs = [r for r in rows if name == "all" or r["set"] == name]
        if not rs:
            continue
        inf = sum(r["status"] == "infeasible" for r in rs)
        offered = [r for r in rs if r["offers"] > 0]
        proven = sum(r["offers"] == 0 and proof(r) for r in rs)
        undecided = sum(r["offers"] == 0 and not proof(r) for r in rs)
        t = sorted(r["to_first_offer"] for r in offered if r["to_first_offer"] is not None)
        s = sorted(r["first_offer_seconds"] for r in offered
                   if r["first_offer_seconds"] is not None)
        e = sorted(r["to_end"] for r in rs if r.get("to_end") is not None)

        def mw(v):
            return "%.2f / %.2f" % (statistics.median(v), v[-1]) if v else "- / -"
        mixed = sum(bool(r.get("safety_mixed")) for r in rs)
        worded = sum(bool(r.get("first_words")) for r in offered)
        lines.append("| %s | %d | %d / %d | %d | %d / %d | %s | %s | %s | %.1f | %d | %s | %d of %d |"
                     % (name, len(rs), inf, len(rs) - inf, len(offered), proven, undecided, mw(t),
                        mw(s), mw(e),
            max(r["wall"] for r in rs), mixed,
            "%d of %d" % (worded, len(offered)) if name in ("words", "all") else "-",
            sum(within(r) for r in rs), len(rs)))
    return "\n".join(lines)


def member_table(rows):
    lines = ["| member | status | offers | first offer | to first offer [s] | wall [s] |",
             "|---|---|---:|---|---:|---:|"]
    for r in rows:
        lines.append("| %s | %s | %d | %s | %s | %.1f |" % (
            r["id"] + (" (%s)" % r["via"] if r.get("via") else ""), r["status"], r["offers"],
            ("%s: %s%s" % (r["first_kind"], r["first_offer"],
                           "; in the command's words: " + r["first_words"].replace("|", "\\|")
                           if r.get("first_words") else "")) if r["offers"] else
            ("none (%s)" % ("proven" if r["complete"] else "undecided")),
            "%.2f" % r["to_first_offer"] if r["to_first_offer"] is not None else "-", r["wall"]))
    return "\n".join(lines)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", default=str(here.parent / "build/release/tools/vernacopter"))
    ap.add_argument("--time-limit", type=float, default=10.0)
    ap.add_argument("--set", default="all", choices=["specs", "words", "all"])
    ap.add_argument("--out")
    ap.add_argument("--table-only")
    a = ap.parse_args()
    if a.table_only:
        rows = [json.loads(x) for x in open(a.table_only, encoding="utf-8") if x.strip()]
    else:
        todo = []
        if a.set in ("specs", "all"):
            todo += list(members())
        if a.set in ("words", "all"):
            todo += list(commands())
        rows = []
        out = open(a.out, "w", encoding="utf-8") if a.out else None
        for m in todo:
            r = measure(a.tool, m, a.time_limit)
            rows.append(r)
            print("%-34s %-11s offers %d first %s  %.2f s" % (
                r["id"], r["status"], r["offers"], r["first_offer"],
                r["to_first_offer"] or -1), file=sys.stderr, flush=True)
            if out:
                out.write(json.dumps(r) + "\n")
                out.flush()
    print(member_table(rows))
    print()
    print(table(rows))


if __name__ == "__main__":
    main()
