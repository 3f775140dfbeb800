#!/bin/sh
# install_test.sh BUILD_DIR SOURCE_DIR WORK_DIR [CXX CXX_FLAGS LINKER_FLAGS]: installs the build
# tree into a fresh prefix (the libraries already built, nothing is compiled again), then
# configures and builds tests/install/consumer against it with find_package(telos), using the
# build's compiler and flags, and runs it: one trial of an installed scenario file and five
# inference steps. Checks the installed layout, that the consumer does not link Open MPI, what
# the consumer prints, and the installed Python module.
set -eu
build=$1
source=$2
work=$3
cxx=${4:-c++}
cxx_flags=${5:-}
linker_flags=${6:-}
rm -rf "$work"
mkdir -p "$work"
prefix=$work/prefix

fail() { echo "install test: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$work/install.log"
for f in bin/telos bin/telos-fake-arm lib/libtelos_core.a lib/libtelos_scenarios_loading.a \
         lib/libtelos_scenarios_trial.a lib/libtelos_scenarios_experiments.a \
         lib/libtelos_scenarios_replay.a lib/telos/telos_ompl_planner.so \
         lib/telos/telos_collision_fcl.so \
         lib/cmake/telos/telosConfig.cmake lib/cmake/telos/telosConfigVersion.cmake \
         include/telos/scenarios/trial_runner.hpp share/telos/scenarios/paper/task1-joystick.yaml \
         share/doc/telos/library.md share/telos/tools/study_report.py \
         share/telos/tools/studyreport/claims.py share/telos/replay/replay.html; do
  [ -e "$prefix/$f" ] || fail "missing $f under the prefix"
done
# With MPI, the program `telos sweep` hands over to under mpirun sits beside telos.
if [ -x "$build/tools/telos-mpi-sweep" ] && [ ! -x "$prefix/bin/telos-mpi-sweep" ]; then
  fail "missing bin/telos-mpi-sweep under the prefix"
fi

# The consumer's own build: Ninja when there is one, ccache when there is one.
generator=""
if command -v ninja > /dev/null; then generator="-G Ninja"; fi
launcher=""
if command -v ccache > /dev/null; then launcher="-DCMAKE_CXX_COMPILER_LAUNCHER=ccache"; fi
# shellcheck disable=SC2086
cmake -S "$source/tests/install/consumer" -B "$work/consumer" $generator $launcher \
      -DCMAKE_BUILD_TYPE=Release -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
      -DCMAKE_CXX_FLAGS="$cxx_flags" -DCMAKE_EXE_LINKER_FLAGS="$linker_flags" \
      > "$work/configure.log" \
  || { cat "$work/configure.log"; fail "configuring the consumer failed"; }
cmake --build "$work/consumer" > "$work/build.log" \
  || { cat "$work/build.log"; fail "building the consumer failed"; }

if ldd "$work/consumer/consumer" | grep -q libmpi; then
  fail "the consumer links Open MPI, though it runs no MPI sweep"
fi

# The consumer plans (no plan cache) with the installed planner and collision modules, named as a
# program of a relocated prefix does (the configured prefix's lib/telos/ is not this one).
out=$(TELOS_PLAN_CACHE=off TELOS_PLANNER_MODULE="$prefix/lib/telos/telos_ompl_planner.so" \
      TELOS_COLLISION_MODULE="$prefix/lib/telos/telos_collision_fcl.so" \
      "$work/consumer/consumer" "$prefix/share/telos/scenarios/paper/task1-joystick.yaml")
echo "$out"
echo "$out" | grep -Eq '^status (goal-reached|time-limit)$' || fail "unexpected trial status"
metrics=$(echo "$out" | sed -n 's/^metrics //p')
[ "$metrics" -gt 0 ] || fail "the trial reported no metrics"
# Pushing toward the left goal makes it the more probable of the two.
echo "$out" | awk '/^p_left / { exit !($2 > 0.5 && $2 < 1) }' || fail "p_left not in (0.5, 1)"
# The installed Python module (when the build has one) imports from the prefix and runs.
pydir=$prefix/lib/python3/dist-packages
if ls "$build"/python/telos/_telos*.so > /dev/null 2>&1 && [ ! -d "$pydir/telos" ]; then
  fail "the build has the Python module but the prefix has no lib/python3/dist-packages/telos"
fi
if [ -d "$pydir/telos" ]; then
  PYTHONPATH=$pydir /usr/bin/python3 -c "
import telos, sys
assert telos.__file__.startswith(sys.argv[1]), telos.__file__
s = telos.load_scenario(sys.argv[2], ['trial.time_limit_s=1'])
print('python', telos.run(s, seed=7).status)" "$pydir" \
    "$prefix/share/telos/scenarios/paper/task1-joystick.yaml" || fail "the installed Python module"
fi
# The installed telos finds its scripts under the prefix: with the installed replay page moved
# aside, replay must fail (it would succeed if it still read the source tree's copy).
"$prefix/bin/telos" run "$prefix/share/telos/scenarios/paper/task1-joystick.yaml" \
    --set trial.time_limit_s=1 --out "$work/run" > /dev/null || fail "the installed telos run"
# The installed telos plans with the installed planner module (bin/../lib/telos/), found by itself.
LD_DEBUG=files "$prefix/bin/telos" run "$prefix/share/telos/scenarios/paper/task1-joystick.yaml" \
    --set trial.time_limit_s=1 --no-plan-cache --quiet --out "$work/run-planned" \
    > /dev/null 2> "$work/run-planned.err" || fail "the installed telos run without plan cache"
grep -q "file=$prefix/lib/telos/telos_ompl_planner.so" "$work/run-planned.err" \
  || fail "the installed telos did not load the installed planner module"
grep -q "file=$prefix/lib/telos/telos_collision_fcl.so" "$work/run-planned.err" \
  || fail "the installed telos did not load the installed collision module"
# (no --set: replay takes the run's own from its summary's provenance)
"$prefix/bin/telos" replay "$work/run/trace.csv" --no-references --quiet --out "$work/r.html" \
  || fail "the installed telos replay"
mv "$prefix/share/telos/replay/replay.html" "$prefix/share/telos/replay/moved.html"
if "$prefix/bin/telos" replay "$work/run/trace.csv" --set trial.time_limit_s=1 --no-references --quiet --out "$work/r2.html" \
    2> /dev/null; then
  fail "the installed telos replay read a page template outside its prefix"
fi
echo "install test: ok"
