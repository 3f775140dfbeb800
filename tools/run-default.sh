#!/bin/sh
# Installs what is missing, builds only the telos tool (not the tests and benchmarks: the
# "telos" build preset), and runs one trial of the default scenario. Arguments go to telos run.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/setup.sh
cmake --preset default >/dev/null
cmake --build --preset telos
build/default/tools/telos run scenarios/paper/task2-joystick.yaml --out out/task2-joystick "$@"
