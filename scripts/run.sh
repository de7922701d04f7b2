#!/usr/bin/env bash
# The newcomer's first command: install what is needed, build, and run the main job.
# For now the main job lists every plugin the build made, checks the example configuration, lints
# the shipped behavior networks and plays the simulator's kick-off scenario with scripted robots
# (truth and pictures in build/run/); once matches exist (see the issues), it plays one.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default
cmake --build --preset default
csf=build/default/bin/csf

"$csf" --version
echo
"$csf" plugins
echo
"$csf" config check examples/config/hello.toml
echo
"$csf" lint --werror networks/*.ebn
echo
mkdir -p build/run
"$csf" sim --scenario sim/scenarios/kickoff_4v4.toml --seed 1 --truth build/run/kickoff.jsonl \
  --render build/run/kickoff
