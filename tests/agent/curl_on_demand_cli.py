#!/usr/bin/env python3
"""Issue 29: the tool opens libcurl only when it makes an HTTP backend (agent/curl_api.hpp),
so that `solve` and the other commands start without libcurl's 30 libraries. Judged by the
dynamic loader's own log (LD_DEBUG=libs): no libcurl for `--help` and a `solve`; libcurl for a
`plan --backend openai` (against a port where nothing listens: the backend is made, the
request fails, which is all this needs).

usage: curl_on_demand_cli.py --tool PATH
"""
import argparse
import os
import subprocess
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), ".."))
from cli_checks import check, finish, free_port  # noqa: E402


def loads_curl(tool, args):
    env = {k: v for k, v in os.environ.items() if not k.startswith("OPENAI_")}
    env["LD_DEBUG"] = "libs"
    p = subprocess.run([tool] + args, capture_output=True, text=True, env=env, timeout=240)
    print("$ vernacopter", " ".join(args), "-> exit", p.returncode)
    return p.returncode, "libcurl" in p.stderr, p.stderr


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    a = ap.parse_args()
    rc, curl, _ = loads_curl(a.tool, ["--help"])
    check(rc == 0 and not curl, "--help: exit 0, libcurl not loaded")
    rc, curl, _ = loads_curl(a.tool, ["solve", "--scenario", "reach_avoid", "--quiet",
                                      "--first-plan", "F[0,30] inside(goal)"])
    check(rc == 0 and not curl, "solve: exit 0, libcurl not loaded")
    url = "http://127.0.0.1:%d/v1" % free_port()
    rc, curl, err = loads_curl(a.tool, ["plan", "--scenario", "reach_avoid", "--backend",
                                        "openai", "--base-url", url, "--retries", "1",
                                        "--one-shot", "Fly to the goal."])
    check(curl, "plan --backend openai: libcurl loaded (exit %d)" % rc)
    check(rc != 0 and "Traceback" not in err and "terminate" not in err,
          "plan against a closed port: a clear failure, not a crash")
    return finish()


if __name__ == "__main__":
    sys.exit(main())
