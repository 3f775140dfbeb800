#!/bin/sh
# Installs what is missing, configures and builds one preset (default: "default").
# Usage: tools/build.sh [default|asan|release]
set -eu
preset=${1:-default}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/setup.sh
cmake --preset "$preset" >/dev/null
cmake --build --preset "$preset"
