#!/usr/bin/env bash
# The newcomer's first command: install what is needed, build, and run the main job: play a
# short match of CS Freiburg against the rushers and print its report (log and pictures of it in
# build/run/). On the way it shows the plugins, checks the example configuration and lints the
# shipped networks against the skill plugins.
set -euo pipefail
cd "$(dirname "$0")/.."

scripts/setup.sh
cmake --preset default
cmake --build --preset default
csf=build/default/bin/csf

"$csf" --version
echo
mkdir -p build/run
"$csf" plugins > build/run/plugins.txt
echo "$(grep -c '^  [A-Z]' build/run/plugins.txt || true) components in the plugins; the list is in build/run/plugins.txt (csf plugins)"
echo
"$csf" config check examples/config/hello.toml
echo
"$csf" lint --werror networks/field_player.ebn networks/goalkeeper.ebn --plugins build/default/plugins
echo
"$csf" match --seconds 60 --halves 2 --seed 1 --log build/run/match.log
echo
"$csf" report build/run/match.log --plots build/run/plots
