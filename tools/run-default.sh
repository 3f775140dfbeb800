#!/bin/sh
# Installs what is missing, builds, and runs one trial of the default scenario.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/build.sh default
build/default/tools/telos run scenarios/paper/task2-joystick.yaml --out out/task2-joystick "$@"
