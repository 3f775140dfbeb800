#!/bin/bash
# Installs what is missing, builds a preset (default: "default") and runs its whole test suite,
# starting the services the tests need and stopping them afterwards.
# Usage: tools/test.sh [default|asan]
set -euo pipefail
preset=${1:-default}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/build.sh "$preset"
export RC_PARAMS=${RC_PARAMS:-"seed=20261213 max_success=100"}
ctest --preset "$preset"
