#!/usr/bin/env bash
# Classic netlib/MIPLIB instances (e.g. HiGHS's check/instances) through the bundled solver and a
# native HiGHS binary on one thread, one solve at a time, same time limit and relative gap.
# Prints a Markdown table: per instance ours (status, objective, time, CPU, nodes, root bound
# before/after the root cut loop, the cut families that fired) and HiGHS (status, objective,
# time, CPU, nodes), with the ratios ours / HiGHS; the last row has the totals.
#
# usage: benchmarks/milp/run_classic.sh FOLDER [--build DIR] [--highs PROGRAM] [--time-limit S]
#                                       [--gap G] [--cuts FAMILIES] [--instances a,b,...]
#                                       [--json FILE]
#   FOLDER           directory with NAME.mps files (afiro, 25fv47, egout, ..., gesa2, ...)
#   --build DIR      build tree with the vernacopter program (default: build/release)
#   --highs PROGRAM  native HiGHS (default: highs on PATH)
#   --time-limit S   per solve (default 60); --gap G relative gap (default 1e-4)
#   --cuts F         passed to `vernacopter milp --cuts` (g, m, c letters, or none)
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
root="$(cd "$here/../.." && pwd)"
[ $# -ge 1 ] || { sed -n '2,16p' "$0"; exit 2; }
case "$1" in -h|--help) sed -n '2,16p' "$0"; exit 0 ;; esac
folder="$1"; shift
build="$root/build/release"
highs="$(command -v highs || true)"
args=()
while [ $# -gt 0 ]; do
  case "$1" in
    --build) build="$2"; shift 2 ;;
    --highs) highs="$2"; shift 2 ;;
    --time-limit|--gap|--cuts|--instances|--json) args+=("$1" "$2"); shift 2 ;;
    *) echo "run_classic.sh: unknown option $1" >&2; exit 2 ;;
  esac
done
[ -n "$highs" ] || { echo "run_classic.sh: no HiGHS program (use --highs)" >&2; exit 2; }
echo "# $(date -u +%FT%TZ), commit $(git -C "$root" rev-parse --short HEAD), $(uptime)" >&2
exec python3 "$here/run_classic.py" "$folder" --tool "$build/tools/vernacopter" --highs "$highs" \
  "${args[@]}"
