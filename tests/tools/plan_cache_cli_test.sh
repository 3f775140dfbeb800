#!/bin/bash
# The on-disk plan cache through the real binary: a cold and a warm run give the same trace
# bytes; a changed planning input plans anew; a corrupt file is reported in one line, ignored and
# replaced; --no-plan-cache neither reads nor writes the cache.
# Usage: plan_cache_cli_test.sh TELOS SOURCE_DIR
set -euo pipefail
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
scenario="$src/scenarios/paper/scene1-joystick.yaml"
export TELOS_PLAN_CACHE="$work/cache"
fail() { echo "FAIL: $*" >&2; exit 1; }
run() {  # run OUT [ARGS...]: a 2 s trial, stderr to OUT.err
  local out=$1; shift
  "$telos" run "$scenario" --out "$work/$out" --quiet --set trial.time_limit_s=2 "$@" \
    2> "$work/$out.err" || fail "telos run $out: $(cat "$work/$out.err")"
}
plans() { find "$work/cache" -name '*.plan' 2> /dev/null | wc -l; }

run cold
[ "$(plans)" -eq 2 ] || fail "a cold run of 2 goals left $(plans) plan files"
cold_file=$(find "$work/cache" -name '*.plan' | sort | head -n 1)
touch "$work/marker"
sleep 0.01
run warm
[ -z "$(find "$work/cache" -name '*.plan' -newer "$work/marker")" ] || fail "a warm run planned"
cmp "$work/cold/trace.csv" "$work/warm/trace.csv" || fail "warm-cache trace differs"
[ "$(plans)" -eq 2 ] || fail "a warm run wrote plan files"
[ -s "$work/warm.err" ] && fail "warm run printed: $(cat "$work/warm.err")"

# Another planner seed is another plan for each goal.
run seeded --set planner.seed=2
[ "$(plans)" -eq 4 ] || fail "a changed planner seed did not plan anew ($(plans) files)"

# A corrupt file: one warning line naming it, the same trace, and a good file in its place.
victim=$cold_file
cp "$victim" "$work/good.plan"
printf 'garbage' | dd of="$victim" bs=1 seek=80 conv=notrunc status=none
run corrupt
cmp "$work/cold/trace.csv" "$work/corrupt/trace.csv" || fail "trace differs after corruption"
[ "$(wc -l < "$work/corrupt.err")" -eq 1 ] || fail "expected one warning: $(cat "$work/corrupt.err")"
grep -q "$victim" "$work/corrupt.err" || fail "the warning does not name the file"
cmp "$victim" "$work/good.plan" || fail "the corrupt file was not replaced by the plan"

# Disabled: an empty cache stays empty.
rm -rf "$work/cache"
run off --no-plan-cache
[ "$(plans)" -eq 0 ] || fail "--no-plan-cache wrote the cache"
cmp "$work/cold/trace.csv" "$work/off/trace.csv" || fail "fresh plans give another trace"
TELOS_PLAN_CACHE=off run off2
[ ! -e "$work/cache" ] || fail "TELOS_PLAN_CACHE=off wrote the cache"
echo "plan cache CLI: ok"
