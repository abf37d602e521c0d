#!/usr/bin/env bash
# The main job: install what is missing, build (release), then fly the paper's treasure hunt
# from its sentence. No language model and no network: the offline translator turns the
# command in share/scenarios/treasure_hunt.json into STL, the planner plans and verifies it,
# the quadrotor model flies it; treasure_hunt.svg (the plan) and treasure_hunt.html (a 3-D
# viewer of the flight, open it in a browser) are written here. It stops at the first verified
# plan (a few seconds; without --first-plan the planner spends its time limit improving it).
# Extra arguments go to
# `vernacopter plan` (--backend openai --model M, say, to ask a model instead).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/install-deps.sh
cmake --preset release >/dev/null
cmake --build --preset release --target vernacopter_cli
command=$(sed -n 's/^ *"command": "\(.*\)",$/\1/p' share/scenarios/treasure_hunt.json)
build/release/tools/vernacopter plan --scenario treasure_hunt --one-shot "$command" --first-plan \
  --time-limit 60 \
  --svg treasure_hunt.svg --html treasure_hunt.html --flight-svg treasure_hunt_flight.svg "$@"
