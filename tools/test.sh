#!/usr/bin/env bash
# The whole test suite: what CI runs (.ci/run) and what the README's quick start names. Every
# test runs once, in one of two builds:
#   sanitize  clang++ 14, ASan+UBSan: every public header compiled on its own (clang parses
#             them about a sixth faster than g++), the Boost suites, the libFuzzer runs, and a
#             smoke set of the tool's runs that calls every subcommand
#   gcc       g++ 12, -O2: the examples and the tool built with g++'s warnings (the example
#             agent loop run), the tool's long end-to-end scripts (label e2e: against the
#             ASan tool they took 102 CPU s, against a g++ build 15; the Boost suites and
#             fuzzers run the library's code under ASan; tests/CMakeLists.txt lists them),
#             the 67 recorded transcripts (plan and eval replays), the pages the tool writes
#             and their browser checks, the install and add_subdirectory consumers (the test
#             presets' label filters; CMakePresets.json)
# The two build and run side by side: on 2 cores each one's long compiles and waiting tests
# fill the other's idle time. Their lines come out prefixed with the preset's name.
# VERNACOPTER_TEST_PRESETS picks others (release: everything in one g++ -O3 build; clang: a
# plain clang++ build; see CMakePresets.json).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
presets=(${VERNACOPTER_TEST_PRESETS:-sanitize gcc})

run_preset() {
  local p=$1 start=$SECONDS
  echo "== configure and build"
  cmake --preset "$p" >/dev/null && cmake --build --preset "$p" || return 1
  echo "== built in $((SECONDS - start)) s; ctest"
  # Three at a time on 2 cores: several tests spend seconds waiting (a browser, a fake chat
  # server's delays), and a third keeps the cores busy meanwhile.
  ctest --preset "$p" -j3 2>&1 | tee "build/$p/ctest-output.txt"
  [ "${PIPESTATUS[0]}" -eq 0 ] || return 1
  echo "== passed, $((SECONDS - start)) s in all"
}

# Tests that ctest did not run (skipped by their own exit code 77, disabled, not run), read
# from its console lines, with the last line each one printed (LastTest.log): nothing is left
# out silently.
report_skipped() {
  local out=build/$1/ctest-output.txt log=build/$1/Testing/Temporary/LastTest.log
  [ -f "$out" ] || return 0
  python3 - "$out" "$log" "$1" <<'PY'
import os, re, sys
out, log, preset = sys.argv[1:]
text = open(log, errors="replace").read() if os.path.exists(log) else ""
for m in re.finditer(r"Test +#\d+: (\S+) \.*\s*\*\*\*(Skipped|Not Run[^0-9]*)", open(out, errors="replace").read()):
    name, why = m.group(1), m.group(2).strip()
    said = re.search(r"^\d+/\d+ Test: " + re.escape(name) + r"\n.*?^Output:\n-+\n(.*?)<end of output>", text, re.S | re.M)
    lines = [l for l in (said.group(1) if said else "").splitlines() if l.strip()]
    print(f"== [{preset}] not run: {name} ({why}){': ' + lines[-1][:160] if lines else ''}")
PY
}

# Every test the presets define runs in exactly one of them: a test whose labels neither
# preset's filter takes (or both take) fails the suite (read from the configured build dirs).
every_test_once() {
  local p
  for p in "${presets[@]}"; do
    ctest --test-dir "build/$p" -N >"build/$p/tests-defined.txt" || return 1
    ctest --preset "$p" -N >"build/$p/tests-run.txt" || return 1
  done
  python3 - "${presets[@]}" <<'PY'
import re, sys
names = lambda f: set(re.findall(r"Test +#\d+: (\S+)", open(f).read()))
defined, runs = set(), {}
for p in sys.argv[1:]:
    defined |= names(f"build/{p}/tests-defined.txt")
    runs[p] = names(f"build/{p}/tests-run.txt")
bad = [f"== not run by any preset: {t}" for t in sorted(defined - set().union(*runs.values()))]
ps = sys.argv[1:]
bad += [f"== run by both {a} and {b}: {t}" for i, a in enumerate(ps) for b in ps[i + 1:]
        for t in sorted(runs[a] & runs[b])]
print("\n".join(bad) if bad else f"== every one of the {len(defined)} tests runs once")
sys.exit(1 if bad else 0)
PY
}
pids=()
for p in "${presets[@]}"; do
  (
    set +e
    run_preset "$p" 2>&1 | sed -u "s/^/[$p] /"
    exit "${PIPESTATUS[0]}"
  ) &
  pids+=($!)
done
status=0
for i in "${!pids[@]}"; do
  if ! wait "${pids[$i]}"; then
    echo "== preset ${presets[$i]}: FAILED (its lines above, prefixed [${presets[$i]}])"
    status=1
  fi
done
every_test_once || status=1
for p in "${presets[@]}"; do report_skipped "$p"; done
exit $status
