#!/usr/bin/env python3
"""Every exit 2 of `vernacopter simulate` and `vernacopter plan` with --json prints exactly one
JSON object on standard output, the error object: status "error" and a message naming the
problem (report_error.hpp), and says the message on standard error too. Groups (one CTest each):

  errors_simulate  each bad option value, a missing or doubled input, an unknown scenario, an
                   unreadable reply, standard input over the limit, a flight over the bound
  simulate_as_solve  simulate reads and plans the spec as solve does: the same warnings (25.1 s
                   past reach_avoid's 25 s end) on stderr and in the JSON, and every field of
                   solve's JSON in simulate's, plus the flight's
  errors_plan      standard input over the REPL's line limit, an unknown approach, a missing
                   transcript; with --http also an unreachable server (the run record is the one
                   object, with status error, the message and backend_failed)

(A file that cannot be written is exit 2 with the result printed all the same and the errors
in output_errors: hardening_cli.py checks that.)

usage: error_json_cli.py --tool PATH --group NAME [--http]
"""
import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # cli_checks
from cli_checks import check, finish, free_port, run_vernacopter  # noqa: E402

SPEC = "F[0,35] inside(goal)"
run = run_vernacopter


def one_object(stdout):
    """The single JSON object on standard output, or None (nothing, two objects, not JSON)."""
    try:
        j = json.loads(stdout)
    except ValueError:
        print("  stdout:", stdout[:400])
        return None
    return j if isinstance(j, dict) else None


def expect_error(tool, args, word, stdin=None):
    p = run(tool, args, stdin=stdin)
    j = one_object(p.stdout)
    what = " ".join(args[:2] + [a for a in args[2:] if a.startswith("--")][:4])
    check(p.returncode == 2, "%s: exit 2" % what)
    check(j is not None and j.get("status") == "error", "%s: one JSON error object" % what)
    message = (j or {}).get("message", "")
    check(word in message, "%s: the message names '%s' (got %r)" % (what, word, message[:200]))
    check(word in p.stderr, "%s: said on stderr too" % what)
    return j


def group_errors_simulate(tool):
    base = ["simulate", "--json", "--scenario", "reach_avoid", "--first-plan",
            "--time-limit", "10"]
    cases = [
        (["simulate", "--json", SPEC], "--scenario is required"),
        (base + ["--reply", "r.txt", SPEC], "not both"),
        (base, "no specification"),
        (base + ["--bogus", SPEC], "unknown option '--bogus'"),
        (base + ["--margin", "lots", SPEC], "--margin"),
        (["simulate", "--json", "--scenario", "reach_avoid", "--time-limit", "0", SPEC],
         "--time-limit must be positive"),
        (["simulate", "--json", "--scenario", "reach_avoid", "--time-limit", "soon", SPEC],
         "--time-limit needs a number"),
        (base + ["--robustness-weight", "1e16", SPEC], "--robustness-weight must be between"),
        (base + ["--wind", "1,2", SPEC], "--wind needs 3 comma-separated numbers"),
        (base + ["--gust", "1,0,1,1,1", SPEC], "--gust needs a positive duration"),
        (base + ["--gusts", "-1,1", SPEC], "--gusts needs a rate >= 0"),
        (base + ["--noise", "-1", SPEC], "--noise must be >= 0"),
        (base + ["--seed", "1.5", SPEC], "--seed must be a whole number"),
        (base + ["--time-scale", "0", SPEC], "--time-scale must be positive"),
        (base + ["--smoothing", "-1", SPEC], "--smoothing must be >= 0"),
        (base + ["--physics-hz", "0", SPEC], "--physics-hz must be above 0 and at most 100000 Hz, got '0'"),
        (base + ["--physics-hz", "240", "--control-hz", "50", SPEC], "whole multiple"),
        (base + ["--hover", "4000", SPEC], "--hover must be between 0 and 3600"),
        (base + ["--slack", "-1", SPEC], "--slack must be >= 0"),
        (base + ["--export", "nowhere", SPEC], "--export takes FORMAT:FILE"),
        (base + ["--rate", "10", SPEC], "--rate goes with --export"),
        (["simulate", "--json", "--scenario", "nowhere", SPEC], "unknown scenario 'nowhere'"),
        (base + ["--reply", "/nonexistent/reply.txt"], "/nonexistent/reply.txt"),
        (base + ["--time-scale", "0.0001", SPEC], "physics steps"),
    ]
    for args, word in cases:
        expect_error(tool, args, word)
    expect_error(tool, base + ["-"], "standard input is larger than the limit",
                 stdin="F" * (65 * 1024))
    # The one non-error for contrast: a bad spec is a negative answer (exit 1), not an error.
    p = run(tool, base + ["F[0,35] inside(nowhere)"])
    j = one_object(p.stdout)
    check(p.returncode == 1 and j is not None and j.get("status") == "invalid_spec",
          "an invalid spec: exit 1, status invalid_spec")


def group_simulate_as_solve(tool):
    args = ["--scenario", "reach_avoid", "--first-plan", "--time-limit", "10", "--margin", "0",
            "--json", "F[0s,25.1s] inside(goal)"]
    solve = run(tool, ["solve"] + args)
    sim = run(tool, ["simulate"] + args)
    js, jf = one_object(solve.stdout) or {}, one_object(sim.stdout) or {}
    # (At margin 0 the flight may break a promise: exit 1 then, the plan satisfied all the same.)
    check(solve.returncode == 0 and sim.returncode in (0, 1) and jf.get("status") == "satisfied",
          "solve and simulate: a satisfied plan")
    warned = js.get("warnings", [])
    check(len(warned) == 1 and "past the scenario's end (25 s)" in warned[0].get("message", ""),
          "solve warns once about 25.1 s")
    check(jf.get("warnings") == warned, "simulate gives solve's warnings in the JSON")
    check("vernacopter simulate: warning: line 1, column 6: the end time 25.1s" in sim.stderr,
          "simulate says the warning on stderr")
    missing = sorted(k for k in js if k not in jf)
    check(not missing, "simulate's JSON has every field of solve's (missing: %s)" % missing)
    check(jf.get("horizon") == js.get("horizon") and jf.get("formula") == js.get("formula") and
          len(jf.get("waypoints", [])) == 36, "the same formula, horizon and 36 waypoints")
    check(jf.get("flown_robustness") is not None and "broken_promises" in jf,
          "and the flight's fields")


def group_errors_plan(tool, http):
    base = ["plan", "--json", "--scenario", "reach_avoid", "--backend", "offline",
            "--first-plan", "--time-limit", "10"]
    # The conversation reads lines of at most 64 KiB: a longer one ends it, exit 2.
    j = expect_error(tool, base, "standard input", stdin="x" * (70 * 1024) + "\nquit\n")
    check(j is not None and "reason" in j and "formula" in j,
          "plan, standard input over the limit: the error object is the run record")
    expect_error(tool, base + ["--approach", "sideways", "--one-shot", "reach the goal"],
                 "--approach must be vernacopter or conventional")
    expect_error(tool, ["plan", "--json", "--backend", "replay", "--replay", "/nonexistent.jsonl",
                        "--one-shot", "x"], "/nonexistent.jsonl")
    if http:
        args = ["plan", "--json", "--scenario", "reach_avoid", "--backend", "openai",
                "--base-url", "http://127.0.0.1:%d/v1" % free_port(), "--retries", "1",
                "--one-shot", "reach the goal"]
        j = expect_error(tool, args, "failed")
        check(j is not None and j.get("backend_failed") is True and "reason" in j,
              "plan, unreachable server: one object, the run record with backend_failed")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--group", required=True, choices=["errors_simulate", "simulate_as_solve", "errors_plan"])
    ap.add_argument("--http", action="store_true")
    a = ap.parse_args()
    if a.group == "errors_simulate":
        group_errors_simulate(a.tool)
    elif a.group == "simulate_as_solve":
        group_simulate_as_solve(a.tool)
    else:
        group_errors_plan(a.tool, a.http)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
