#!/usr/bin/env bash
# Compares the bundled MILP solver with cbc, glpsol and HiGHS (npm `highs`, WebAssembly) on the
# benchmark set that milp_gen_models writes: planning-shaped models and a few classic MILPs.
# One solve at a time, same time limit for all; prints a Markdown table of status, objective,
# final bound and gap (one formula for every solver: |objective − bound| / |objective|),
# time to first incumbent, time to optimal, wall time.
#
# usage: benchmarks/milp/run.sh [--build DIR] [--time-limit S] [--quick] [--solvers LIST]
#                               [--json FILE]
#   --build DIR      a build tree configured with -DVERNACOPTER_BUILD_BENCHMARKS=ON
#                    (default: build/release, the release preset's)
#   --time-limit S   per solve (default 60)
#   --quick          the three smallest models only
#   --solvers LIST   comma-separated subset of ours,cbc,glpsol,highs (default: all)
#   --json FILE      also write every answer as JSON
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
build="$root/build/release"
limit=60
quick=""
solvers="ours,cbc,glpsol,highs"
json=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --time-limit) limit="$2"; shift 2 ;;
    --quick) quick="--quick"; shift ;;
    --solvers) solvers="$2"; shift 2 ;;
    --json) json=(--json "$2"); shift 2 ;;
    -h|--help) sed -n '2,16p' "$0"; exit 0 ;;
    *) echo "run.sh: unknown option $1" >&2; exit 2 ;;
  esac
done

cmake --build "$build" --target vernacopter_cli milp_gen_models >&2
models="$build/benchmarks/milp/models"
rm -rf "$models"
"$build/benchmarks/milp/milp_gen_models" "$models" $quick >&2

if [[ ",$solvers," == *",highs,"* ]] && [ ! -d "$here/node_modules/highs" ]; then
  (cd "$here" && npm ci --no-audit --no-fund >&2) ||
    { echo "run.sh: cannot install the highs npm package; leaving HiGHS out" >&2;
      solvers="$(echo ",$solvers," | sed 's/,highs,/,/; s/^,//; s/,$//')"; }
fi
for s in cbc glpsol; do
  if [[ ",$solvers," == *",$s,"* ]] && ! command -v "$s" >/dev/null; then
    echo "run.sh: $s not installed (tools/install-deps.sh installs it); leaving it out" >&2
    solvers="$(echo ",$solvers," | sed "s/,$s,/,/; s/^,//; s/,\$//")"
  fi
done

exec python3 "$here/run.py" --models "$models" --tool "$build/tools/vernacopter" \
  --time-limit "$limit" --solvers "$solvers" "${json[@]}"
