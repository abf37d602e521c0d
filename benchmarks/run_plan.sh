#!/usr/bin/env bash
# Planner figures for the paper's two scenarios with the GPT-4o specifications
# (tests/data/specs/*_gpt4o.txt, and the treasure hunt with the door as an until): our encoding's size next to stlpy's, the bundled solver's
# first plan and 10 s plan (bench_plan), then cbc and HiGHS (npm `highs`, see benchmarks/milp)
# on the very model the planner builds, exported by `vernacopter solve --export-mps/-lp`.
# Wall-clock figures: run on an idle machine.
#
# usage: benchmarks/run_plan.sh [--build DIR] [--time-limit S]
#   --build DIR      a build tree configured with -DVERNACOPTER_BUILD_BENCHMARKS=ON
#                    (default: build/release, the release preset's)
#   --time-limit S   for cbc and HiGHS (default 60)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/.." && pwd)"
build="$root/build/release"
limit=60
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --time-limit) limit="$2"; shift 2 ;;
    -h|--help) sed -n '2,11p' "$0"; exit 0 ;;
    *) echo "run_plan.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

cmake --build "$build" --target bench_plan vernacopter_cli >&2
echo "## bundled solver (bench_plan)"
"$build/benchmarks/bench_plan" --benchmark_counters_tabular=true

work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
echo
echo "## the same models with other solvers (time limit $limit s)"
echo
echo "| scenario | solver | status | objective (L1) | first solution [s] | wall [s] |"
echo "|---|---|---|---|---|---|"
for name in reach_avoid_gpt4o treasure_hunt_gpt4o treasure_hunt_until; do
  spec="$(cat "$root/tests/data/specs/$name.txt")"
  "$build/tools/vernacopter" solve --scenario "${name%_*}" --first-plan --quiet --json \
    --export-mps "$work/$name.mps" --export-lp "$work/$name.lp" "$spec" > "$work/$name.json" || true
  if command -v cbc >/dev/null; then
    start=$(date +%s.%N)
    cbc "$work/$name.mps" sec "$limit" solve > "$work/$name.cbc" 2>&1 || true
    wall=$(echo "$(date +%s.%N) - $start" | bc)
    status=$(grep -m1 -oE "Result - [A-Za-z ]+" "$work/$name.cbc" | sed 's/Result - //' || echo "?")
    obj=$(grep -m1 -oE "Objective value: +[-0-9.e+]+" "$work/$name.cbc" | awk '{print $3}' || true)
    first=$(grep -m1 -oE "Cbc0012I Integer solution of [-0-9.e+]+ found .* \(([0-9.]+) seconds\)" \
              "$work/$name.cbc" | grep -oE "\([0-9.]+ seconds\)" | tr -d '()a-z ' || true)
    printf "| %s | cbc | %s | %s | %s | %.2f |\n" "$name" "$status" "${obj:--}" "${first:--}" "$wall"
  fi
  if command -v node >/dev/null && [ -d "$root/benchmarks/milp/node_modules/highs" ]; then
    line=$(node "$root/benchmarks/milp/highs_run.js" "$work/$name.lp" "$limit" 2>/dev/null || true)
    python3 - "$name" "$line" <<'PY'
import json, sys
name, line = sys.argv[1], sys.argv[2]
try:
    d = json.loads(line)
except Exception:
    print(f"| {name} | HiGHS | error | - | - | - |")
    sys.exit()
f = lambda v: "-" if v is None else (f"{v:.4g}" if isinstance(v, float) else str(v))
print(f"| {name} | HiGHS | {d.get('status')} | {f(d.get('objective'))} | "
      f"{f(d.get('first_incumbent_seconds'))} | {f(d.get('seconds'))} |")
PY
  fi
done
