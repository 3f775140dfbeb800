#!/bin/bash
# The collision module through the real binary (the dynamic loader's own log, LD_DEBUG=files):
# `--help` and `validate` never map the module or FCL; planning maps both; a run with the module
# mapped from the start (LD_PRELOAD) writes the same bytes as one that loads it on its own; a
# missing or foreign module is one line on stderr naming the path tried, exit code 2, no crash.
# Usage: collision_module_cli_test.sh TELOS SOURCE_DIR
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
[ $# -eq 2 ] || fail "usage: $0 TELOS SOURCE_DIR"
telos=$1
scenario="$2/scenarios/paper/task2-joystick.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset TELOS_COLLISION_MODULE
export TELOS_PLAN_CACHE="$work/cache"
# What the dynamic loader opened, by file name (LD_DEBUG=files writes "file=NAME [0]; ...").
opened() { grep -Eo 'file=[^ ]+' "$1" | sed 's/^file=//' | sort -u; }
heavy='telos_collision_fcl|libfcl|libccd|liboctomap'
run() {  # run OUT [ARGS...]: a 5 s trial, stderr to OUT.err, the exit code returned
  local out=$1; shift
  local rc=0
  "$telos" run "$scenario" --out "$work/$out" --quiet --set trial.time_limit_s=5 "$@" \
    2> "$work/$out.err" || rc=$?
  return $rc
}

LD_DEBUG=files "$telos" --help > /dev/null 2> "$work/help.err" || fail "--help failed"
if opened "$work/help.err" | grep -E "$heavy"; then fail "--help loaded the above"; fi
LD_DEBUG=files "$telos" validate "$scenario" > /dev/null 2> "$work/validate.err" \
  || fail "validate failed: $(grep -v '^ *[0-9]*:' "$work/validate.err" | tail -n 3)"
if opened "$work/validate.err" | grep -E "$heavy"; then fail "validate loaded the above"; fi

# A run fills the plan cache first: planning asks exact questions, so it maps the module and FCL.
# Then one from the cache, which loads the module only if a tick needs an exact answer.
LD_DEBUG=files run plan \
  || fail "planning run failed: $(grep -v '^ *[0-9]*:' "$work/plan.err" | tail -n 3)"
opened "$work/plan.err" | grep -q 'telos_collision_fcl.so' || fail "planning loaded no module"
opened "$work/plan.err" | grep -q 'libfcl' || fail "planning loaded no FCL"
module=$(opened "$work/plan.err" | grep 'telos_collision_fcl.so' | head -n 1)
run late || fail "run failed: $(tail -n 3 "$work/late.err")"

# Loading early or late changes no byte. A sanitizer build's runtime must stay the first object
# the loader maps, so it goes ahead of the module in LD_PRELOAD.
preload=$(ldd "$telos" | awk '/lib(asan|ubsan)\.so/ { printf "%s ", $3 }')"$module"
LD_PRELOAD="$preload" run early || fail "preloaded run failed: $(tail -n 3 "$work/early.err")"
cmp "$work/late/trace.csv" "$work/early/trace.csv" || fail "the preloaded run's trace differs"
cmp "$work/plan/trace.csv" "$work/early/trace.csv" || fail "the cached plans' trace differs"

# No module: one line naming the path tried, exit code 2 (planning needs exact answers).
rc=0; TELOS_COLLISION_MODULE="$work/none.so" run missing --no-plan-cache || rc=$?
[ "$rc" -eq 2 ] || fail "a missing module gave exit code $rc: $(cat "$work/missing.err")"
[ "$(wc -l < "$work/missing.err")" -eq 1 ] || fail "expected one line: $(cat "$work/missing.err")"
grep -q "collision module: TELOS_COLLISION_MODULE names $work/none.so" "$work/missing.err" \
  || fail "the error does not name the path tried: $(cat "$work/missing.err")"

# A shared object that is no collision module (the C library's math part).
libm=$(ldd "$telos" | awk '/libm\.so/ { print $3 }')
if [ -n "$libm" ]; then
  rc=0; TELOS_COLLISION_MODULE="$libm" run foreign --no-plan-cache || rc=$?
  [ "$rc" -eq 2 ] || fail "a foreign shared object gave exit code $rc: $(cat "$work/foreign.err")"
  grep -q "$libm has no entry point" "$work/foreign.err" || fail "$(cat "$work/foreign.err")"
fi
echo "collision module CLI: ok"
