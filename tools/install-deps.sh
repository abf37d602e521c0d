#!/usr/bin/env bash
# Installs the Debian 12 packages vernacopter needs to build, test and benchmark.
# A no-op (no apt call at all) when everything is already there.
set -euo pipefail
packages=(
  g++ clang-14 libclang-rt-14-dev cmake ninja-build clang-format
  libeigen3-dev libboost-dev libboost-test-dev libbenchmark-dev
  nlohmann-json3-dev libcurl4-openssl-dev
  coinor-cbc glpk-utils doxygen
  pybind11-dev python3-dev python3-numpy python3-pytest  # the Python module (python/)
  chromium  # the flight viewer's browser test (tests/viz/browser_check.py)
  nodejs  # the pages' scripts parse (tools/lint_pages.py)
)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi
echo "install-deps: installing ${missing[*]}" >&2
export DEBIAN_FRONTEND=noninteractive
sudo_cmd=()
[ "$(id -u)" -eq 0 ] || sudo_cmd=(sudo)
"${sudo_cmd[@]}" apt-get update -q
"${sudo_cmd[@]}" apt-get install -y -q --no-install-recommends "${missing[@]}"
