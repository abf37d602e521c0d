#!/usr/bin/env bash
# The whole test suite: release build with g++, ASan+UBSan build with clang++ (which also
# builds and runs the libFuzzer target), each through ctest. This is what CI runs (.ci/run) and
# what the README's quick start names. VERNACOPTER_TEST_PRESETS picks others (clang: a plain
# clang++ release build; see CMakePresets.json).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
presets=(${VERNACOPTER_TEST_PRESETS:-release sanitize})
for p in "${presets[@]}"; do
  echo "== preset $p: configure and build"
  cmake --preset "$p" >/dev/null
  cmake --build --preset "$p"
done
status=0
for p in "${presets[@]}"; do
  echo "== preset $p: ctest"
  ctest --preset "$p" -j2 || status=1
done
exit $status
