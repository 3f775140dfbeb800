#!/bin/bash
# The planner module through the real binary: a run whose plans are all in the plan cache never
# maps the module, OMPL or ODE (the loader's own log, LD_DEBUG=files); a run that plans loads the
# module (and OMPL with it) and gives the same trace; a missing, unloadable or foreign module is
# one line on stderr naming the path tried, exit code 2, no crash.
# Usage: planner_module_cli_test.sh TELOS SOURCE_DIR
set -euo pipefail
fail() { echo "FAIL: $*" >&2; exit 1; }
[ $# -eq 2 ] || fail "usage: $0 TELOS SOURCE_DIR"
telos=$1
scenario="$2/scenarios/paper/scene1-joystick.yaml"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
unset TELOS_PLANNER_MODULE
export TELOS_PLAN_CACHE="$work/cache"
run() {  # run OUT [ARGS...]: a 1 s trial, stderr to OUT.err, the exit code returned
  local out=$1; shift
  local rc=0
  "$telos" run "$scenario" --out "$work/$out" --quiet --set trial.time_limit_s=1 "$@" \
    2> "$work/$out.err" || rc=$?
  return $rc
}
# What the dynamic loader opened, by file name (LD_DEBUG=files writes "file=NAME [0]; ...").
opened() { grep -Eo 'file=[^ ]+' "$1" | sed 's/^file=//' | sort -u; }
heavy='telos_ompl_planner|libompl|libode|libboost_(serialization|filesystem|system)'

# Cold: every plan computed, so the module and OMPL are loaded.
LD_DEBUG=files run cold || fail "cold run failed: $(tail -n 3 "$work/cold.err")"
opened "$work/cold.err" | grep -q 'telos_ompl_planner.so' || fail "a planning run loaded no module"
opened "$work/cold.err" | grep -q 'libompl' || fail "a planning run loaded no OMPL"

# Warm: every plan from the cache: neither the module nor what it links is ever mapped.
LD_DEBUG=files run warm || fail "warm run failed"
if opened "$work/warm.err" | grep -E "$heavy"; then
  fail "a run whose plans are all cached loaded the above"
fi
cmp "$work/cold/trace.csv" "$work/warm/trace.csv" || fail "warm-cache trace differs"

# Planning without a module: one line naming the path tried, exit code 2.
rc=0; TELOS_PLANNER_MODULE="$work/none.so" run missing --no-plan-cache || rc=$?
[ "$rc" -eq 2 ] || fail "a missing module gave exit code $rc: $(cat "$work/missing.err")"
[ "$(wc -l < "$work/missing.err")" -eq 1 ] || fail "expected one line: $(cat "$work/missing.err")"
grep -q "$work/none.so" "$work/missing.err" || fail "the error does not name the path tried"

# A file that is not a shared object.
printf 'not a module\n' > "$work/text.so"
rc=0; TELOS_PLANNER_MODULE="$work/text.so" run text --no-plan-cache || rc=$?
[ "$rc" -eq 2 ] || fail "an unloadable module gave exit code $rc: $(cat "$work/text.err")"
[ "$(wc -l < "$work/text.err")" -eq 1 ] || fail "expected one line: $(cat "$work/text.err")"
grep -q "cannot load $work/text.so" "$work/text.err" || fail "unexpected: $(cat "$work/text.err")"

# A shared object that is no planner module (the C library's math part).
libm=$(ldd "$telos" | awk '/libm\.so/ { print $3 }')
if [ -n "$libm" ]; then
  rc=0; TELOS_PLANNER_MODULE="$libm" run foreign --no-plan-cache || rc=$?
  [ "$rc" -eq 2 ] || fail "a foreign shared object gave exit code $rc: $(cat "$work/foreign.err")"
  grep -q "$libm has no entry point" "$work/foreign.err" || fail "$(cat "$work/foreign.err")"
fi

# The module named explicitly plans the same trace.
module=$(opened "$work/cold.err" | grep 'telos_ompl_planner.so' | head -n 1)
TELOS_PLANNER_MODULE="$module" run named --no-plan-cache || fail "$(cat "$work/named.err")"
cmp "$work/cold/trace.csv" "$work/named/trace.csv" || fail "the named module planned another trace"

# Plans filed with one module are never read with a rebuilt one (its size and time are part of
# the build's identity): a touched copy plans again, with the same trace.
cp "$module" "$work/copy.so"
TELOS_PLAN_CACHE="$work/cache2" TELOS_PLANNER_MODULE="$work/copy.so" run first \
  || fail "$(cat "$work/first.err")"
touch -d '+1 second' "$work/copy.so"
touch "$work/marker"
TELOS_PLAN_CACHE="$work/cache2" TELOS_PLANNER_MODULE="$work/copy.so" run rebuilt \
  || fail "$(cat "$work/rebuilt.err")"
[ -n "$(find "$work/cache2" -name '*.plan' -newer "$work/marker")" ] \
  || fail "plans of another module build were used"
cmp "$work/cold/trace.csv" "$work/rebuilt/trace.csv" || fail "the rebuilt module's trace differs"
echo "planner module CLI: ok"
