#!/usr/bin/env python3
"""`simulate --replan --html`: the flight viewer shows the replans (viz/flight_html.hpp).

The reach-avoid plan at margin 0 under moderate gusts, replanned in the air (a replan comes at
sample 1: the tracking error passes the plan's 0.1 mm), with no wall-clock deadline (a loaded
machine must not change what is drawn). Checks, against the command's own JSON: the page's
data has one entry per replan, in order, with its time, taken and late flags and why; a taken
replan's path starts at the flown position of its sample (the past is fixed) and has one point
per sample from there to the end; a replan not taken has no path; the summary line counts
them. Then the page in headless Chromium (browser_check.py --expect-replans: no script error,
the count drawn, the replans' orange on the screenshot); skipped (77) only without Chromium.

usage: replan_viewer_cli.py --tool PATH --work DIR
"""
import argparse
import json
import os
import re
import subprocess
import sys

here = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(here, ".."))
sys.path.insert(0, os.path.join(here, "..", "sim"))
from cli_checks import check, finish  # noqa: E402
from margin_cli import js, run  # noqa: E402  (tests/sim/: the same runner and JSON reader)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    html = os.path.join(a.work, "replanned_flight.html")
    spec = open(os.path.join(here, "..", "data", "specs", "reach_avoid_gpt4o.txt")).read()
    p = run(a.tool, ["simulate", "--scenario", "reach_avoid", "--first-plan", "--json",
                     "--time-limit", "120", "--margin", "0", "--replan", "--replan-deadline",
                     "1000", "--replan-search", "750", "--gusts", "0.3,5", "--noise", "0.005", "--seed", "1",
                     "--margin-cache", os.path.join(a.work, "margins.json"), "--html", html,
                     spec], timeout=900)
    d = js(p)
    replans = d.get("replans") or []
    taken = [e for e in replans if e["taken"]]
    check(len(taken) >= 1, "%d replans, %d taken (at least one to show)" %
          (len(replans), len(taken)))
    page = open(html, encoding="utf-8").read() if os.path.exists(html) else ""
    m = re.search(r"window\.FLIGHT=(\{.*?\});\n", page, flags=re.S)
    check(m is not None, "the page has its flight data")
    shown = json.loads(m.group(1)).get("replans") if m else None
    check(shown is not None and len(shown) == len(replans),
          "the page has the JSON's %d replans (%s)" %
          (len(replans), None if shown is None else len(shown)))
    steps = len(d.get("waypoints") or []) - 1
    for e, s in zip(replans, shown or []):
        check(abs(s["t"] - e["t"]) <= 1e-3 and s["taken"] == e["taken"] and
              s["late"] == e["late"] and s["why"] == e["why"],
              "replan at sample %d: time, taken, late and why as in the JSON" % e["sample"])
        if e["taken"]:
            check(len(s["path"]) == steps + 1 - e["sample"],
                  "replan at sample %d: one path point per sample %d..%d (%d)" %
                  (e["sample"], e["sample"], steps, len(s["path"])))
            check(bool(s["path"]) and
                  max(abs(u - v) for u, v in zip(s["path"][0], s["at"])) <= 2e-3,
                  "replan at sample %d: the path starts at the flown position %s" %
                  (e["sample"], s["at"]))
        else:
            check(not s["path"], "replan at sample %d: not taken, no path" % e["sample"])
    summary = "%d replan(s): %d taken, %d too late" % (
        len(replans), len(taken), sum(1 for e in replans if e["late"]))
    check(summary in page, "the summary says '%s'" % summary)
    status = finish()
    if status:
        return status
    b = subprocess.run([sys.executable, os.path.join(here, "browser_check.py"),
                        "--expect-replans", str(len(replans)), html], text=True, timeout=600)
    return b.returncode


if __name__ == "__main__":
    sys.exit(main())
