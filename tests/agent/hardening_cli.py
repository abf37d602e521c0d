#!/usr/bin/env python3
"""Issue 25's reproductions (secrets, values, JSON errors, unwritable output, messages), each
against the tool as a user would run it; HTTP against fake_openai.py, started here on
127.0.0.1. Groups (one CTest each):

  harden_secrets     a server that echoes the key (and the URL's password, and the Basic
                     authorization made of it) in successful replies: neither appears on stderr,
                     stdout, in the --json object, the transcript, a replay of a transcript that
                     holds them, eval's trials.jsonl, its report or its "at most N calls" line
  harden_values      --timeout inf and 1e16 are no limit; --max-tokens, --seed (plan and eval's
                     seed+k), --syntax-rounds and --replay-index out of range are exit 2 naming
                     the option and its range, and nothing is sent; in range they are sent exactly
  harden_json        with --json, plan's exit-2 paths (unreadable transcript, replay index out of
                     range, bad base URL, missing --prompts) print a JSON error; simulate and plan
                     with an unwritable --html/--csv/--svg still print the result, with the error
  harden_stdout      every command with standard output on /dev/full exits non-zero and says so
  harden_messages    a reply over 16 MiB, HTTP 301/302, the translator's own size limit: each
                     message names what happened
  harden_diagnosis   plan prints an infeasible spec's diagnosis once (text, --quiet, --json)

usage: hardening_cli.py --tool PATH --group NAME --work DIR
"""
import argparse
import base64
import json
import os
import shutil
import subprocess
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))  # cli_checks
from cli_checks import check, finish  # noqa: E402
from fake_openai import FakeServer  # noqa: E402

KEY = "sk-echo-KEY-93b1f0c2aa"
USER, PASSWORD = "alice", "pw-S3cret-77"
BASIC = base64.b64encode((USER + ":" + PASSWORD).encode()).decode()
GOOD = ("I keep off all obstacles.\n<F[0s, 24.5s] inside(goal) & G[0s, 24.5s] (outside(obstacle1) & "
        "outside(obstacle2) & outside(obstacle3) & outside(obstacle4) & outside(obstacle5) & "
        "outside(obstacle6) & outside(obstacle7))>")
SPEC = "F[0,35] inside(goal)"
COMMAND = "Reach the goal while avoiding all obstacles."
INT64_MAX = 9223372036854775807

def run(tool, args, env_extra=None, stdin=None, stdout=None, timeout=300):
    env = dict(os.environ)
    env.pop("OPENAI_BASE_URL", None)
    env.pop("OPENAI_API_KEY", None)
    env.update(env_extra or {})
    t0 = time.time()
    if stdout is None:
        p = subprocess.run([tool] + args, input=stdin, capture_output=True, text=True, env=env,
                           timeout=timeout)
    else:
        p = subprocess.run([tool] + args, input=stdin, stdout=stdout, stderr=subprocess.PIPE,
                           text=True, env=env, timeout=timeout)
        p.stdout = ""
    print("$ vernacopter", " ".join(a if len(a) < 120 else a[:60] + "..." for a in args),
          "-> exit", p.returncode, "in %.1f s" % (time.time() - t0))
    if p.stderr:
        print("  stderr:", p.stderr.strip()[:3000].replace("\n", "\n          "))
    return p


def as_json(text):
    try:
        return json.loads(text)
    except ValueError:
        print("  not JSON:", text[:500])
        return {}


def read(path):
    with open(path, encoding="utf-8", errors="replace") as f:
        return f.read()


def fresh(path):
    shutil.rmtree(path, ignore_errors=True)
    os.makedirs(path)
    return path


def no_secret(text, what):
    check(KEY not in text, what + ": no key")
    check(PASSWORD not in text and BASIC not in text, what + ": no password")


def secret_url(server):
    return "http://%s:%s@127.0.0.1:%d/v1" % (USER, PASSWORD, server.port)


def group_secrets(tool, work):
    s = FakeServer()
    d = fresh(os.path.join(work, "secrets"))
    transcript = os.path.join(d, "t.jsonl")
    # The key, echoed in successful replies (planner and semantic checker), as a debugging proxy.
    s.set_script([{"content": GOOD + "\nkey: " + KEY, "echo_auth": True},
                  {"content": "<accepted> (you sent " + KEY + ")"}])
    one = ["plan", "--scenario", "reach_avoid", "--backend", "openai", "--base-url", s.url,
           "--first-plan", "--time-limit", "10", "--one-shot", "Reach the goal."]
    p = run(tool, one + ["--json", "--transcript-out", transcript], {"OPENAI_API_KEY": KEY})
    check(p.returncode == 0 and as_json(p.stdout).get("status") == "satisfied", "plan satisfied")
    check(s.requests and s.requests[0]["headers"].get("Authorization") == "Bearer " + KEY,
          "the key is sent")
    check("assistant:" in p.stderr and "[hidden]" in p.stderr, "the echo is shown, hidden")
    no_secret(p.stderr, "plan --json: stderr progress")
    no_secret(p.stdout, "plan --json: the JSON object")
    tx = read(transcript)
    check("[hidden]" in tx, "the transcript holds the reply, hidden")
    no_secret(tx, "the transcript")
    # The text output, with the progress on stdout.
    s.set_script([{"content": GOOD + "\nkey: " + KEY}, {"content": "<accepted> " + KEY}])
    p = run(tool, one, {"OPENAI_API_KEY": KEY})
    check(p.returncode == 0 and "status: satisfied" in p.stdout, "text output: satisfied")
    no_secret(p.stdout + p.stderr, "plan text output")
    # A transcript that holds the key (written before this fix, or by another program),
    # replayed: the key of the environment is hidden in all that is printed.
    leaky = os.path.join(d, "leaky.jsonl")
    with open(leaky, "w", encoding="utf-8") as f:
        f.write(tx.replace("[hidden]", KEY))
    check(KEY in read(leaky), "the leaky transcript holds the key")
    for extra in ([], ["--json"]):
        p = run(tool, ["plan", "--backend", "replay", "--replay", leaky, "--first-plan",
                       "--time-limit", "10"] + extra, {"OPENAI_API_KEY": KEY})
        check(p.returncode == 0, "the leaky transcript replays " + " ".join(extra))
        no_secret(p.stdout + p.stderr, "replay " + " ".join(extra))
    # user:password in the base URL, echoed as written and as the Basic authorization.
    s.set_script([{"content": GOOD + "\nurl: " + secret_url(s) + " pw " + PASSWORD,
                   "echo_auth": True},
                  {"content": "<accepted>"}])
    p = run(tool, ["plan", "--scenario", "reach_avoid", "--backend", "openai", "--base-url",
                   secret_url(s), "--first-plan", "--time-limit", "10", "--json",
                   "--one-shot", "Reach the goal."])
    check(p.returncode == 0, "plan through a URL with a password")
    check(s.requests and s.requests[0]["headers"].get("Authorization") == "Basic " + BASIC,
          "the URL's user:password is sent as Basic authorization")
    no_secret(p.stdout + p.stderr, "plan with user:password@")
    # eval: trials.jsonl, every record's config, the report, the "at most" line.
    def echo(body):  # the semantic checker sees the path in words; the planner writes the spec
        checker = "The planned flight:" in json.dumps(body.get("messages", []))
        return {"content": ("<accepted> " if checker else GOOD + " ") + KEY + " " + PASSWORD,
                "echo_auth": True}
    s.set_responder(echo)
    out = fresh(os.path.join(d, "eval"))
    p = run(tool, ["eval", "--scenario", "reach_avoid", "--trials", "2", "--backend", "openai",
                   "--base-url", secret_url(s), "--first-plan", "--time-limit", "10",
                   "--out", out], {"OPENAI_API_KEY": KEY})
    check(p.returncode == 0, "eval over HTTP completes")
    check("to http://127.0.0.1:%d/v1, model" % s.port in p.stderr,
          "the 'at most N calls' line names the URL without its password")
    recs = [json.loads(line) for line in read(os.path.join(out, "trials.jsonl")).splitlines()
            if line.strip()]
    check(len(recs) == 2 and all(r["config"]["base_url"] == "http://127.0.0.1:%d/v1" % s.port
                                 for r in recs), "config.base_url without the password")
    everything = p.stdout + p.stderr
    for name in sorted(os.listdir(out)):
        everything += read(os.path.join(out, name))
    check("[hidden]" in read(os.path.join(out, "trials.jsonl")), "the records hold the echo, hidden")
    no_secret(everything, "eval: stdout, stderr and every file of --out")
    # A resume compares the configuration on disk with the one in memory: the same.
    p = run(tool, ["eval", "--scenario", "reach_avoid", "--trials", "2", "--backend", "openai",
                   "--base-url", secret_url(s), "--first-plan", "--time-limit", "10",
                   "--out", out, "--resume"], {"OPENAI_API_KEY": KEY})
    check(p.returncode == 0 and "2 already recorded, 0 to run" in p.stderr,
          "the resume accepts the records (same configuration)")
    # A placeholder key (local servers need none) is not a secret: JSON stays JSON.
    for placeholder in ("null", "true", "EMPTY"):
        p = run(tool, ["check", "--scenario", "reach_avoid", SPEC, "--json"],
                {"OPENAI_API_KEY": placeholder})
        check(p.returncode == 0 and as_json(p.stdout).get("ok") is True,
              "OPENAI_API_KEY=%s: the JSON is intact" % placeholder)
    s.close()


def group_values(tool, work):
    s = FakeServer()
    one = ["plan", "--scenario", "reach_avoid", "--backend", "openai", "--base-url", s.url,
           "--first-plan", "--time-limit", "10", "--json", "--checkers", "syntax",
           "--one-shot", "Reach the goal."]
    # --timeout inf (and 1e16) is no limit: a reply after 1.5 s is taken.
    for t in ("inf", "1e16"):
        s.set_script([{"delay": 1.5, "content": GOOD}])
        p = run(tool, one + ["--timeout", t, "--retries", "1"])
        check(p.returncode == 0 and as_json(p.stdout).get("status") == "satisfied",
              "--timeout %s waits for a reply after 1.5 s" % t)
    # Out of range: exit 2, the option and its range named, nothing sent.
    bad = [
        (["--max-tokens", "3e9"], "--max-tokens must be a whole number from 1 to 2147483647"),
        (["--max-tokens", "2.5"], "--max-tokens must be a whole number from 1 to 2147483647"),
        (["--seed", "nan"], "--seed must be a whole number from -9223372036854775808 to "
                            "9223372036854775807"),
        (["--seed", "9223372036854775808"], "--seed must be a whole number from"),
        (["--seed", "1e19"], "--seed must be a whole number from"),
        (["--syntax-rounds", "1e30"], "--syntax-rounds must be a whole number from 0 to 10000"),
        (["--max-nudges", "-1"], "--max-nudges must be a whole number from 0 to 10000"),
        (["--timeout", "nan"], "--timeout must be positive (seconds; 1e9 or more, or inf, for no limit)"),
    ]
    for extra, message in bad:
        s.set_script([{"content": GOOD}])
        p = run(tool, one + extra)
        check(p.returncode == 2 and message in p.stderr, " ".join(extra) + ": exit 2, " + message)
        check(as_json(p.stdout).get("status") == "error", " ".join(extra) + ": a JSON error")
        check(len(s.requests) == 0, " ".join(extra) + ": nothing sent")
    p = run(tool, ["plan", "--backend", "replay", "--replay", "nowhere.jsonl", "--replay-index",
                   "1e30", "--json"])
    check(p.returncode == 2 and "--replay-index must be a whole number from 0 to" in p.stderr,
          "--replay-index 1e30: exit 2 with its range")
    # In range: sent exactly.
    for extra, field, value in [(["--max-tokens", "2147483647"], "max_tokens", 2147483647),
                                (["--seed", str(INT64_MAX)], "seed", INT64_MAX),
                                (["--seed", "-9223372036854775808"], "seed", -INT64_MAX - 1),
                                (["--seed", "1e3"], "seed", 1000)]:
        s.set_script([{"content": GOOD}])
        p = run(tool, one + extra)
        sent = s.requests[0]["body"].get(field) if s.requests else None
        check(p.returncode == 0 and sent == value,
              " ".join(extra) + ": sent %s = %s (got %s)" % (field, value, sent))
    # eval: trial k is sent seed+k, which must fit as well.
    out = fresh(os.path.join(work, "values_eval"))
    s.set_responder(lambda body: {"content": GOOD})
    ev = ["eval", "--scenario", "reach_avoid", "--trials", "2", "--backend", "openai",
          "--base-url", s.url, "--checkers", "syntax", "--first-plan", "--time-limit", "10",
          "--out", out]
    p = run(tool, ev + ["--seed", str(INT64_MAX)])
    check(p.returncode == 2 and "--seed must be at most %d here" % (INT64_MAX - 2) in p.stderr,
          "eval --seed INT64_MAX --trials 2: exit 2 naming the most it can be")
    check(len(s.requests) == 0, "eval: nothing sent")
    p = run(tool, ev + ["--seed", str(INT64_MAX - 2)])
    seeds = sorted(q["body"].get("seed") for q in s.requests)
    check(p.returncode == 0 and seeds == [INT64_MAX - 1, INT64_MAX],
          "eval --seed INT64_MAX-2: trials sent INT64_MAX-1 and INT64_MAX (got %s)" % seeds)
    s.close()


def group_json(tool, work):
    d = fresh(os.path.join(work, "json"))
    transcript = os.path.join(d, "offline.jsonl")
    p = run(tool, ["plan", "--scenario", "reach_avoid", "--backend", "offline", "--first-plan",
                   "--time-limit", "10", "--one-shot", COMMAND, "--quiet",
                   "--transcript-out", transcript])
    check(p.returncode == 0 and os.path.exists(transcript), "a transcript to replay")
    cases = [
        (["--backend", "replay", "--replay", os.path.join(d, "missing.jsonl")], "missing.jsonl"),
        (["--backend", "replay", "--replay", d], d),
        (["--backend", "replay", "--replay", transcript, "--replay-index", "5"], "5"),
        (["--scenario", "reach_avoid", "--backend", "openai", "--base-url", "ftp://example.com/v1",
          "--one-shot", "Reach the goal."], "is not an http:// or https:// URL"),
        (["--scenario", "reach_avoid", "--backend", "offline", "--prompts",
          os.path.join(d, "no-prompts"), "--one-shot", COMMAND], "no-prompts"),
    ]
    for args, word in cases:
        p = run(tool, ["plan", "--json"] + args)
        j = as_json(p.stdout)
        check(p.returncode == 2 and j.get("status") == "error" and word in j.get("message", ""),
              "plan --json %s: exit 2 and a JSON error naming '%s'" % (" ".join(args[:4]), word))
    # simulate: files that cannot be written; the result is still printed, with the errors.
    nowhere = os.path.join(d, "no-such-dir")
    files = ["--html", os.path.join(nowhere, "f.html"), "--csv", os.path.join(nowhere, "f.csv"),
             "--svg", os.path.join(nowhere, "f.svg")]
    sim = ["simulate", "--scenario", "reach_avoid", "--first-plan", "--time-limit", "10", SPEC]
    p = run(tool, sim + files + ["--json"])
    j = as_json(p.stdout)
    check(p.returncode == 2, "simulate --json, unwritable files: exit 2")
    check(j.get("status") == "satisfied" and j.get("max_tracking_error") is not None,
          "simulate --json: the result is printed")
    check(len(j.get("output_errors", [])) == 3 and all(nowhere in e for e in j["output_errors"]),
          "simulate --json: the three errors in the JSON")
    check(p.stderr.count("vernacopter simulate: ") >= 3, "simulate: each error on stderr")
    p = run(tool, sim + files)
    check(p.returncode == 2 and "status: satisfied" in p.stdout and "tracking error" in p.stdout
          and "written to" not in p.stdout, "simulate text: the result, no file claimed written")
    full = ["--html", "/dev/full", "--svg", "/dev/full"]
    p = run(tool, sim + full + ["--json"])
    check(p.returncode == 2 and len(as_json(p.stdout).get("output_errors", [])) == 2,
          "simulate --json to /dev/full: exit 2, both errors in the JSON")
    # plan: the same for its files.
    p = run(tool, ["plan", "--scenario", "reach_avoid", "--backend", "offline", "--first-plan",
                   "--time-limit", "10", "--one-shot", COMMAND, "--json",
                   "--svg", os.path.join(nowhere, "p.svg"), "--html", "/dev/full"])
    j = as_json(p.stdout)
    check(p.returncode == 2 and j.get("status") == "satisfied" and
          len(j.get("output_errors", [])) == 2 and j.get("flown_robustness") is not None,
          "plan --json, unwritable --svg and --html: the result, the flight and both errors")


def group_stdout(tool, work):
    d = fresh(os.path.join(work, "stdout"))
    commands = [
        ["--help"],
        ["check", "--scenario", "reach_avoid", SPEC],
        ["check", "--scenario", "reach_avoid", SPEC, "--json"],
        ["solve", "--scenario", "reach_avoid", "--first-plan", "--time-limit", "10", SPEC],
        ["milp", "--help"],
        ["translate", "--scenario", "reach_avoid", "Reach the goal."],
        ["plan", "--scenario", "reach_avoid", "--backend", "offline", "--first-plan",
         "--time-limit", "10", "--one-shot", COMMAND, "--json"],
        ["simulate", "--scenario", "reach_avoid", "--first-plan", "--time-limit", "10", SPEC],
        ["eval", "--scenario", "reach_avoid", "--trials", "1", "--backend", "offline",
         "--first-plan", "--time-limit", "10", "--quiet", "--out", os.path.join(d, "eval")],
    ]
    for c in commands:
        with open("/dev/full", "w") as full:
            p = run(tool, c, stdout=full)
        check(p.returncode != 0 and "cannot write standard output" in p.stderr,
              "%s > /dev/full: non-zero exit and a message" % " ".join(c[:2]))
    # The same commands on a working stdout still exit as before.
    p = run(tool, ["check", "--scenario", "reach_avoid", SPEC])
    check(p.returncode == 0 and "F[0,35] inside(goal)" in p.stdout, "check to a pipe: exit 0")


def group_messages(tool, work):
    s = FakeServer()
    one = ["plan", "--scenario", "reach_avoid", "--backend", "openai", "--base-url", s.url,
           "--first-plan", "--time-limit", "10", "--json", "--one-shot", "Reach the goal."]
    s.set_script([{"content": "x" * (17 << 20)}])
    p = run(tool, one)
    check(p.returncode == 2 and "is larger than 16 MiB" in p.stderr and "cannot reach" not in p.stderr,
          "a reply over 16 MiB: exit 2, 'larger than 16 MiB', not 'cannot reach'")
    check(len(s.requests) == 1, "a reply too large is not retried")
    s.set_script([{"status": 301, "headers": {"Location": "https://elsewhere.example/v1/chat/completions"},
                   "body": "moved"}])
    p = run(tool, one)
    check(p.returncode == 2 and "redirected the request (HTTP 301) to "
          "https://elsewhere.example/v1/chat/completions" in p.stderr and
          "check the base URL" in p.stderr and "check the model name" not in p.stderr,
          "HTTP 301: the redirect, its Location and the base URL to check")
    check(len(s.requests) == 1, "a redirect is not followed or retried")
    s.set_script([{"status": 302, "body": "found"}])
    p = run(tool, one)
    check(p.returncode == 2 and "redirected the request (HTTP 302) without saying where" in p.stderr
          and "check the model name" not in p.stderr, "HTTP 302 without a Location")
    s.close()
    # The translator's own size limit: a scene of 400 obstacles, avoided in 20 windows.
    with open(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "share",
                           "scenarios", "reach_avoid.json"), encoding="utf-8") as f:
        sc = json.load(f)
    sc["name"] = "pillars"
    sc["objects"] = sc["objects"][:1] + [
        {"name": "pillar%d" % (i + 1), "role": "obstacle",
         "box": [-4.9 + (i % 40) * 0.2, -4.85 + (i % 40) * 0.2, -4.9 + (i // 40) * 0.5,
                 -4.85 + (i // 40) * 0.5, 3.0, 3.1]} for i in range(400)]
    scene = os.path.join(work, "pillars.json")
    with open(scene, "w", encoding="utf-8") as f:
        json.dump(sc, f)
    command = " ".join("Avoid all obstacles between %d and %d seconds." % (i, i + 1)
                       for i in range(20))
    p = run(tool, ["translate", "--scenario", scene, command])
    text = p.stdout + p.stderr
    check(p.returncode == 1 and "over the limit of 64 KiB" in text and "internal error" not in text,
          "the translator's size limit is named, not an internal error")
    check(len(text) < 20000, "the refusal does not quote the whole 246 KB specification")


def group_diagnosis(tool, work):
    base = ["plan", "--scenario", "reach_avoid", "--backend", "offline", "--time-limit", "10",
            "--one-shot", "Go to the goal in the first 2 seconds."]
    line = "Conjunct 1 cannot be met even on its own"
    p = run(tool, base)
    check(p.returncode == 1 and "status: infeasible" in p.stdout, "infeasible, exit 1")
    check(p.stdout.count(line) == 1, "text: the diagnosis once (%d)" % p.stdout.count(line))
    p = run(tool, base + ["--quiet"])
    check(p.stdout.count(line) == 1, "--quiet: the diagnosis once (%d)" % p.stdout.count(line))
    p = run(tool, base + ["--json"])
    j = as_json(p.stdout)
    check(line in j.get("reason", ""), "--json: the reason holds the diagnosis")
    check(p.stderr.count(line) == 1, "--json: the progress shows it once (%d)" % p.stderr.count(line))


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--group", required=True)
    ap.add_argument("--work", required=True)
    a = ap.parse_args()
    os.makedirs(a.work, exist_ok=True)
    {"harden_secrets": group_secrets, "harden_values": group_values, "harden_json": group_json,
     "harden_stdout": group_stdout, "harden_messages": group_messages,
     "harden_diagnosis": group_diagnosis}[a.group](a.tool, a.work)
    return finish()


if __name__ == "__main__":
    sys.exit(main())
