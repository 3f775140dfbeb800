#!/bin/bash
# The first command of a new user builds only what the default run needs: tools/run-default.sh
# builds the `telos` build preset, whose one target is the telos tool, and the commands that
# build it (asked of the build tool, nothing is built) compile no test and no benchmark and
# link neither GoogleTest nor Google Benchmark, and they build the OMPL planner module, which a
# first run opens because its plan cache is empty.
# Usage: default_build_test.sh SOURCE_DIR BUILD_DIR MAKE_PROGRAM
set -u
src=$1
build=$2
make_program=$3
fail() { echo "FAIL: $*"; exit 1; }

[ "$(jq -c '.buildPresets[] | select(.name == "telos") | [.configurePreset, .targets]' \
      "$src/CMakePresets.json")" = '["default",["telos"]]' ] ||
  fail "the telos build preset is not the default configuration's telos target alone"
grep -q '^cmake --build --preset telos$' "$src/tools/run-default.sh" ||
  fail "tools/run-default.sh does not build the telos preset"
grep -q '^build/default/tools/telos run scenarios/paper/task2-joystick.yaml ' \
  "$src/tools/run-default.sh" || fail "tools/run-default.sh does not run the default scenario"

case $(basename "$make_program") in
  ninja*) ;;
  *) echo "skipped: the build tool is not ninja ($make_program)"; exit 77 ;;
esac
commands=$("$make_program" -C "$build" -t commands telos) || fail "ninja -t commands telos"
[ -n "$commands" ] || fail "no commands build telos"
echo "$commands" | grep -q -- '-o tools/telos$\|-o tools/telos ' || fail "no link of tools/telos"
echo "$commands" | grep -q -- '-o lib/telos/telos_ompl_planner.so' ||
  fail "building telos does not build the planner module a first run opens to plan"
echo "$commands" | grep -q -- '-o lib/telos/telos_collision_fcl.so' ||
  fail "building telos does not build the collision module every simulating run opens"
bad=$(echo "$commands" | grep -E "$src/(tests|bench)/|gtest|gmock|benchmark|rapidcheck")
[ -z "$bad" ] || fail "building telos also builds tests or benchmarks: $(echo "$bad" | head -3)"
echo "default build: telos alone ($(echo "$commands" | wc -l) commands)"
