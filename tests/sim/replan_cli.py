#!/usr/bin/env python3
"""`simulate --replan` (issue 29): a gusty reach-avoid flight of the margin-0 plan breaks its
spec open loop (exit 1, flown robustness < 0) and keeps it when it replans in the air; the JSON
lists every replan (sample, time, why, planner seconds, taken or late) and the monitor's
interval per plan sample, which holds the flown robustness; the text report says the replans;
the default disturbance observer's calibrated margin is below that of --observer 0; a bad
--replan-deadline, --replan-search or --observer is exit 2 naming the option.

usage: replan_cli.py --tool PATH --work DIR
"""
import argparse
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from cli_checks import check, finish  # noqa: E402
from margin_cli import js, run  # noqa: E402  (tests/sim/: the same runner and JSON reader)


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    cache = os.path.join(a.work, "margins.json")
    if os.path.exists(cache):  # a rerun in the same build dir must calibrate afresh too
        os.remove(cache)
    spec_file = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "data", "specs",
                             "reach_avoid_gpt4o.txt")
    spec = open(spec_file).read()
    # The moderate level of benchmarks/run_gusts.py; no wall-clock verdict in a test (a loaded
    # machine, the sanitizers): the deadline is generous.
    base = ["simulate", "--scenario", "reach_avoid", "--first-plan", "--time-limit", "60",
            "--gusts", "0.3,5", "--noise", "0.005", "--seed", "1", "--margin", "0",
            "--margin-cache", cache]

    p = run(a.tool, base + ["--json", spec])
    d = js(p)
    check(p.returncode == 1 and d.get("flight_satisfies_spec") is False,
          "open loop at margin 0: the flight breaks its spec (exit %d)" % p.returncode)
    check((d.get("flown_robustness") or 0) < 0, "open loop: flown robustness %s < 0"
          % d.get("flown_robustness"))
    check("replans" not in d, "open loop: no replans field")

    # A generous search too (the default 0.2 s could cut the replans of a loaded machine).
    generous = ["--replan-deadline", "60", "--replan-search", "45"]
    p = run(a.tool, base + ["--json", "--replan"] + generous + [spec])
    d = js(p)
    check(p.returncode == 0 and d.get("flight_satisfies_spec") is True,
          "--replan: the flight satisfies its spec (exit %d, flown robustness %s)"
          % (p.returncode, d.get("flown_robustness")))
    check(d.get("flown_collision_free") is True, "--replan: no flown collision")
    check((d.get("replan_margin") or 0) > 0, "--replan at margin 0: the replans ask the "
          "calibrated margin (%s)" % d.get("replan_margin"))
    reps = d.get("replans") or []
    check(d.get("replans_taken", 0) >= 1 and len(reps) >= d.get("replans_taken", 0),
          "--replan: %d replans, %s taken" % (len(reps), d.get("replans_taken")))
    fields = {"sample", "t", "why", "seconds", "deadline", "taken", "late", "status", "route",
              "margin", "robustness"}
    check(all(fields <= set(r) for r in reps), "--replan: every replan has its fields")
    check(all(0 < r["sample"] < 35 and r["deadline"] == 60 and not r["late"] for r in reps),
          "--replan: samples within the plan, the deadline given, none late")
    check(all(r["why"].startswith(("predicted robustness", "tracking error")) for r in reps),
          "--replan: each replan says why")
    check(all(r["robustness"] >= r["margin"] for r in reps if r["taken"]),
          "--replan: a taken plan keeps its margin over past and future")
    mon = d.get("monitor") or []
    rho = d.get("flown_robustness")
    check(len(mon) == 36, "--replan: the monitor's interval at each of the 36 samples")
    check(rho is not None and all((lo is None or lo <= rho + 1e-9) and
                                  (hi is None or hi >= rho - 1e-9) for lo, hi in mon),
          "--replan: every interval holds the flown robustness")
    check(mon and mon[-1][0] is not None and abs(mon[-1][0] - rho) < 1e-9,
          "--replan: the last interval is exact")

    p = run(a.tool, base + ["--replan"] + generous + ["--quiet", spec])
    check(p.returncode == 0 and "replans: " in p.stdout and "taken" in p.stdout
          and "the flight satisfies the specification" in p.stdout,
          "--replan: the text report says the replans")

    p = run(a.tool, base + ["--replan", "--replan-deadline", "0", spec])
    check(p.returncode == 2 and "--replan-deadline" in p.stderr,
          "--replan-deadline 0: exit 2 naming the option")
    p = run(a.tool, base + ["--replan", "--replan-search", "0", spec])
    check(p.returncode == 2 and "--replan-search" in p.stderr,
          "--replan-search 0: exit 2 naming the option")
    # The disturbance observer is on by default (0.1 s): its calibrated margin is smaller than
    # the DSL loop's alone (--observer 0), each calibrated under its own cache key.
    auto = list(base) + ["--json"]
    auto[auto.index("--margin") + 1] = "auto"
    on = (js(run(a.tool, auto + [spec])).get("margin_auto") or {}).get("metres")
    off_run = js(run(a.tool, auto + ["--observer", "0", spec]))
    off = (off_run.get("margin_auto") or {}).get("metres")
    check(on is not None and off is not None and 0 < on < off,
          "the observer's calibrated margin %s m below --observer 0's %s m" % (on, off))
    check((off_run.get("margin_auto") or {}).get("cached") is False,
          "--observer 0: calibrated under its own key")
    p = run(a.tool, base + ["--observer", "-1", spec])
    check(p.returncode == 2 and "--observer" in p.stderr, "--observer -1: exit 2 naming the option")
    return finish()


if __name__ == "__main__":
    sys.exit(main())
