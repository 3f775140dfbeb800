#!/bin/sh
# Installs what is missing, builds, and runs the main job on the default scenario.
set -eu
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/build.sh default
build/default/tools/telos version
