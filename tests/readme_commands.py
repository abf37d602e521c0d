#!/usr/bin/env python3
"""The README's shell commands, run as written (issue 24): every `sh` block of README.md is
split into commands (backslash continuations joined, comments dropped) and each command that
calls `vernacopter` runs in one scratch directory, in order, with the built tool first on PATH
and nothing else prepared, so a command that names a file only a developer has fails here.
Commands that need a language model or a server, and the long evaluations, are skipped and
listed with the reason. Exit 0 only when every command that ran exited as the README says."""
import argparse
import os
import pathlib
import re
import subprocess
import sys
import tempfile
import time

# (pattern, reason): a command matching one is listed as skipped, never run.
SKIPS = [
    (r"--backend openai|OPENAI_BASE_URL=|OPENAI_API_KEY", "needs a model server"),
    (r"^(ollama|llama-server|vllm) ", "starts or fetches a model"),
    (r"^tools/", "the quick start's scripts (CI runs tools/test.sh itself)"),
    (r"eval .*--trials 50", "a 100-trial evaluation (minutes)"),
    (r"eval --replay", "all 67 recorded runs (a minute and more; tool_eval_replay runs them)"),
    (r"eval merge shard-", "merges the shards of the 100-trial evaluation above (tool_eval_shards "
     "runs a merge)"),
    (r"--replan .*tests/data/specs/", "a strong-gust replanned flight from the repository's spec "
     "files: its replans' wall-clock deadlines make the outcome depend on the machine's load "
     "(tool_replan_issue29 and browser_replan_viewer run --replan)"),
]


def commands(readme):
    """The shell commands of the README's sh blocks, continuation lines joined."""
    out, block, cur = [], False, ""
    for line in readme.read_text().splitlines():
        if line.startswith("```"):
            block = line.strip() == "```sh" if not block else False
            continue
        if not block:
            continue
        text = cur + line.strip()
        if text.endswith("\\"):
            cur = text[:-1] + " "
            continue
        cur = ""
        text = re.sub(r"\s+#.*$", "", text) if not text.startswith("#") else ""
        if text:
            out.append(text)
    return out


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument("--tool", required=True)
    ap.add_argument("--readme", required=True)
    ap.add_argument("--timeout", type=float, default=240)
    args = ap.parse_args()
    tool = pathlib.Path(args.tool).resolve()
    ran, failed, skipped = 0, [], []
    with tempfile.TemporaryDirectory(prefix="readme-") as work:
        bin_dir = pathlib.Path(work) / "bin"
        bin_dir.mkdir()
        (bin_dir / "vernacopter").symlink_to(tool)
        env = dict(os.environ, PATH=f"{bin_dir}:{os.environ.get('PATH', '')}")
        for var in ("OPENAI_BASE_URL", "OPENAI_API_KEY"):  # the offline default, as documented
            env.pop(var, None)
        run_dir = pathlib.Path(work) / "run"
        run_dir.mkdir()
        for cmd in commands(pathlib.Path(args.readme)):
            if "vernacopter" not in cmd.split("#")[0]:
                continue
            reason = next((why for pat, why in SKIPS if re.search(pat, cmd)), None)
            if reason:
                skipped.append((cmd, reason))
                continue
            start = time.monotonic()
            try:
                p = subprocess.run(["bash", "-c", "set -o pipefail; " + cmd], cwd=run_dir, env=env,
                                   stdin=subprocess.DEVNULL, capture_output=True, text=True,
                                   timeout=args.timeout)
                code, out = p.returncode, p.stdout + p.stderr
            except subprocess.TimeoutExpired:
                code, out = "timeout", ""
            ran += 1
            took = time.monotonic() - start
            print(f"[{'ok' if code == 0 else 'FAIL'}] exit {code}, {took:.1f} s: {cmd[:110]}")
            if code != 0:
                failed.append(cmd)
                print("    " + "\n    ".join(out.strip().splitlines()[-15:]))
    print(f"\n{ran} README commands run, {len(failed)} failed, {len(skipped)} skipped:")
    for cmd, why in skipped:
        print(f"  skipped ({why}): {cmd[:100]}")
    if ran == 0:
        print("no README command was run: the extraction is broken")
        return 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
