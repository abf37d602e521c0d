#!/usr/bin/env python3
"""Issue 28: the ranked relaxations of a command without a plan, through the tool. Groups:

  relax_solve         `solve`: the offers printed once and in --json (`relaxations`), each with
                      a verified plan; --relax flies the first: status `relaxed`, never
                      `satisfied`, exit 1
  relax_plan          `plan --one-shot` (offline translator): the offers printed once, the
                      diagnosis once, `relaxations` in --json; --relax: `relaxed`, exit 1
  relax_conversation  the REPL with a scripted person: `y` flies the first offer (its path
                      shown, the flight simulated), a number picks another, `n` goes back to
                      the command
  relax_proof         a spec with no offer of any kind (three goals in an order and with
                      deadlines no flight meets, even with one change): `solve` says so, the
                      search complete (a proof), though the diagnosis is not

Every line of the diagnosis is printed once (counted in the output of each), and every run
whose outcome is checked has a 600 s limit (a loaded sanitizer build is slow; the searches
here end long before it).

usage: relax_cli.py --tool PATH --group NAME
"""
import argparse
import json
import math
import os
import re
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from cli_checks import check, finish, run_vernacopter  # noqa: E402

# The goal of reach_avoid is about 7 m (Chebyshev) from the start at 0.5 m/s: 2 s cannot do.
SPEC = "F[0s,2.1s] inside(goal) & G[0s,24.5s] outside(obstacle1)"
COMMAND = "Go to the goal in the first 2 seconds."
# Two conjuncts: a later deadline, and (ranked after it) the goal dropped.
COMMAND2 = "Go to the goal in the first 2 seconds and avoid obstacle1."
HEADER = "The nearest tasks that can be flown:"
DIAGNOSIS = "cannot be met even on its own"
LIMIT = ["--time-limit", "600"]
# benchmarks/specs' reach_avoid/order3_deadline: the goal by 7.7 s (it is 7.5 m away at 0.5 m/s:
# 15 s), the north-east corner after it by 16.1 s and the south-east one after that by 24.5 s
# (7 m further: 14 s). Every deadline at the horizon, or any two goals dropped, still leaves
# the corners 14 s apart after the goal or the corner at 10 s at the earliest.
ORDER3 = ("F[0s,8.16667s] inside(goal) & (!(x >= 3.5 & y >= 3.5) U[0s,8.16667s] inside(goal)) & "
          "F[0s,16.3333s] (x >= 3.5 & y >= 3.5) & (!(x >= 3.5 & y <= -3.5) U[0s,16.3333s] "
          "(x >= 3.5 & y >= 3.5)) & F[0s,24.5s] (x >= 3.5 & y <= -3.5) & "
          + " & ".join("G[0s,24.5s] outside(obstacle%d)" % i for i in range(1, 8)))
NONE = "No relaxation of the kinds tried"


run = run_vernacopter
# The offline translator's clause, and the offer said in it (translate/reword.hpp).
WORDS = 'in your words: "in the first '
WAS = 'instead of "in the first 2 seconds"'
DT = 0.7  # reach_avoid


def check_words(offer):
    """The offer's words name a deadline the parser reads as the offer's own step."""
    words = offer.get("words", "")
    m = re.match(r'^"in the first ([0-9.]+) seconds" instead of "in the first 2 seconds"$', words)
    d = re.match(r"^reach goal by ([0-9.]+) s instead of", offer.get("description", ""))
    check(m is not None and d is not None, "--json: the first offer's words (%r)" % words)
    if m and d:
        said = float(m.group(1))
        step = round(float(d.group(1)) / DT)
        check(math.floor(said / DT + 1e-9) == step and math.floor((said - 1) / DT + 1e-9) < step,
              "--json: %s s is read as the offer's step %d, and a second less is not" % (said, step))


def check_once(out, text, what):
    """Each line of the diagnosis `text` is in `out` exactly once."""
    lines = [x.strip() for x in (text or "").splitlines() if x.strip()]
    check(len(lines) >= 3, "%s: the diagnosis has its lines (%d)" % (what, len(lines)))
    counts = {x: out.count(x) for x in lines}
    check(all(c == 1 for c in counts.values()),
          "%s: every line of the diagnosis once %s" % (what, [c for c in counts.values()]))


def diagnosis_of(j):
    """The diagnosis in `plan`'s --json: the attempt's message after its first line (the
    planner's reason, "no plan satisfies the specification", which each status line repeats)."""
    message = ((j.get("attempts") or [{}])[0]).get("message", "")
    return message.split("\n", 1)[1] if "\n" in message else ""


def as_json(p):
    try:
        return json.loads(p.stdout)
    except ValueError:
        print("  stdout:", p.stdout[-2000:])
        print("  stderr:", p.stderr[-2000:])
        return {}


def group_solve(tool):
    base = ["solve", "--scenario", "reach_avoid", "--quiet"] + LIMIT
    p = run(tool, base + [SPEC])
    check(p.returncode == 1 and "status: infeasible" in p.stdout, "text: infeasible, exit 1")
    check(p.stdout.count(HEADER) == 1, "text: the offers once (%d)" % p.stdout.count(HEADER))
    check(p.stdout.count(DIAGNOSIS) == 1,
          "text: the diagnosis once (%d)" % p.stdout.count(DIAGNOSIS))
    check("1. reach goal by " in p.stdout, "text: the first offer is a later deadline, in words")
    j = as_json(run(tool, base + ["--json", SPEC]))
    check_once(p.stdout, (j.get("diagnosis") or {}).get("text"), "text")
    offers = j.get("relaxations") or []
    check(j.get("status") == "infeasible" and len(offers) >= 1, "--json: infeasible with offers")
    check(all(o.get("robustness") is not None and o["robustness"] >= 0 for o in offers),
          "--json: every offer's plan verifies (robustness >= 0)")
    check(offers and offers[0]["kind"] == "window_end" and offers[0]["unit"] == "s"
          and "instead of 2.1 s" in offers[0]["description"],
          "--json: the first offer is the later deadline, in seconds")
    check(not any(o["safety"] for o in offers), "--json: no offer touches the avoidance")
    p = run(tool, base + ["--json", "--relax", SPEC])
    j = as_json(p)
    check(p.returncode == 1, "--relax: exit 1 (the task as given was not met)")
    check(j.get("status") == "relaxed", "--relax: status relaxed (%s)" % j.get("status"))
    check(j.get("relaxation") == (offers[0]["description"] if offers else None),
          "--relax: the first offer is the one flown")
    check(j.get("original_formula", "").startswith("F[0,3] inside(goal)")
          and j.get("formula") == (offers[0]["formula"] if offers else None),
          "--relax: the original and the relaxed formula")
    check(j.get("robustness") is not None and j["robustness"] >= 0 and len(j.get("waypoints", []))
          > 1, "--relax: the relaxed plan, verified, with its waypoints")
    check("diagnosis" in j, "--relax: the diagnosis of the task as given is kept")


def group_plan(tool):
    base = ["plan", "--scenario", "reach_avoid", "--backend", "offline"] + LIMIT + [
        "--one-shot", COMMAND]
    p = run(tool, base)
    text = p.stdout
    check(p.returncode == 1 and "status: infeasible" in p.stdout, "text: infeasible, exit 1")
    check(p.stdout.count(HEADER) == 1, "text: the offers once (%d)" % p.stdout.count(HEADER))
    check(p.stdout.count(DIAGNOSIS) == 1,
          "text: the diagnosis once (%d)" % p.stdout.count(DIAGNOSIS))
    check(WORDS in p.stdout and WAS in p.stdout,
          "text: the first offer in the command's words")
    p = run(tool, base + ["--quiet"])
    check(p.stdout.count(HEADER) == 1, "--quiet: the offers once (%d)" % p.stdout.count(HEADER))
    check(p.stdout.count(WORDS) == 1 and WAS in p.stdout,
          "--quiet: the first offer in the command's words, once")
    p = run(tool, base + ["--json"])
    j = as_json(p)
    offers = j.get("relaxations") or []
    check(j.get("status") == "infeasible" and offers, "--json: infeasible, with offers")
    check_words(offers[0] if offers else {})
    check(p.stderr.count(HEADER) == 1, "--json: the progress shows the offers once")
    check(j.get("first_offer_seconds") is not None, "--json: the time to the first offer")
    message = diagnosis_of(j)
    check_once(text, message, "text")
    check_once(p.stderr, message, "--json's progress")
    p = run(tool, base + ["--json", "--relax"])
    j = as_json(p)
    check(p.returncode == 1, "--relax: exit 1")
    check(j.get("status") == "relaxed" and j.get("success") is False,
          "--relax: relaxed, not a success (%s)" % j.get("status"))
    segs = j.get("segments") or []
    check(len(segs) == 1 and segs[0].get("relaxation") == (offers[0]["description"] if offers
                                                             else None),
          "--relax: the segment flies the first offer")
    check(len(j.get("waypoints", [])) > 1 and j.get("goal_reaching") is True,
          "--relax: the relaxed flight reaches the goal")


def group_conversation(tool):
    base = ["plan", "--scenario", "reach_avoid", "--backend", "offline"] + LIMIT + ["--simulate"]
    # y: the first offer is flown.
    p = run(tool, base + ["--json"], stdin=COMMAND2 + "\ny\nquit\n")
    j = as_json(p)
    message = diagnosis_of(j)
    check_once(p.stderr, message, "y, --json's progress")
    t = run(tool, base, stdin=COMMAND2 + "\ny\nquit\n")
    check(t.returncode == 1 and "status: relaxed" in t.stdout and "flying offer 1:" in t.stdout,
          "y, text: the first offer flown, status relaxed, exit 1")
    check_once(t.stdout, message, "y, text")
    check(p.returncode == 1, "y: exit 1 (a relaxation is not the task as given)")
    check("fly offer 1? [y / n / a number" in p.stderr, "y: the person is asked")
    check("offer 1, the path (top view" in p.stderr and "|" in p.stderr, "y: each offer's path is shown, a top view and in words")
    check("flying offer 1:" in p.stderr, "y: the first offer is flown")
    check(WORDS in p.stderr and WAS in p.stderr, "y: the first offer in the person's words")
    check(j.get("status") == "relaxed", "y: status relaxed (%s)" % j.get("status"))
    segs = j.get("segments") or []
    check(len(segs) == 1 and segs[0].get("accepted") and segs[0].get("relaxation"),
          "y: one accepted segment flying the offer")
    check(len(j.get("waypoints", [])) > 1 and j.get("flown_goal_reaching") is not None,
          "y: the offer's path is flown (simulated)")
    first = (j.get("relaxations") or [{}])[0].get("description")
    # A number: that offer.
    n = len(j.get("relaxations") or [])
    if n >= 2:
        j2 = as_json(run(tool, base + ["--json"], stdin=COMMAND2 + "\n2\nquit\n"))
        segs = j2.get("segments") or []
        check(len(segs) == 1 and segs[0].get("relaxation") == j2["relaxations"][1]["description"],
              "2: the second offer is flown")
    else:
        check(False, "at least two offers to pick from (%d)" % n)
    # n: back to the command; the next command is planned and accepted as usual.
    p = run(tool, base[:-1] + ["--json"],
            stdin=COMMAND2 + "\nn\nGo to the goal and avoid all obstacles.\ny\nquit\n")
    j3 = as_json(p)
    check(j3.get("status") == "satisfied" and p.returncode == 0,
          "n: back to the command; the next one is satisfied (%s)" % j3.get("status"))
    check(all(not s.get("relaxation") for s in j3.get("segments") or []),
          "n: no segment flies an offer")
    check(first is not None and "reach goal by" in first, "the first offer in words: " + str(first))


def group_proof(tool):
    base = ["solve", "--scenario", "reach_avoid", "--quiet"] + LIMIT
    p = run(tool, base + ["--json", ORDER3])
    j = as_json(p)
    check(p.returncode == 1 and j.get("status") == "infeasible", "--json: infeasible, exit 1")
    check(j.get("relaxations") == [], "--json: no offer (%s)" % [
        o.get("description") for o in j.get("relaxations") or []])
    check(j.get("relaxations_complete") is True,
          "--json: the search is complete: a proof that no offer of the kinds exists")
    t = run(tool, base + [ORDER3])
    check(t.stdout.count(NONE) == 1, "text: no offer of the kinds tried, said once")
    check_once(t.stdout, (j.get("diagnosis") or {}).get("text"), "text")


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--group", required=True)
    a = ap.parse_args()
    {"relax_solve": group_solve, "relax_plan": group_plan,
     "relax_conversation": group_conversation, "relax_proof": group_proof}[a.group](a.tool)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
