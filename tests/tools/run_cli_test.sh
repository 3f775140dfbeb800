#!/bin/bash
# telos run: two runs with the same scenario and seed write byte-identical trace.csv and
# summary.json; a broken scenario fails with file:line:column and leaves no output behind.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

scenario="$src/scenarios/paper/task2-joystick.yaml"
"$telos" run "$scenario" --seed 7 --out "$work/a" --set trial.time_limit_s=5 --quiet || fail "run a"
"$telos" run "$scenario" --seed 7 --out "$work/b" --set trial.time_limit_s=5 --quiet || fail "run b"
cmp -s "$work/a/trace.csv" "$work/b/trace.csv" || fail "trace.csv differs between identical runs"
cmp -s "$work/a/summary.json" "$work/b/summary.json" || fail "summary.json differs"
[ "$(wc -l < "$work/a/trace.csv")" -eq 501 ] || fail "expected a header and 500 rows"
head -1 "$work/a/trace.csv" | grep -q '^t,q1,q2,q3,q4,q5,q6,gripper,ee_x' || fail "trace header"
grep -q '"seed": 7' "$work/a/summary.json" || fail "summary seed"
grep -q '"rbii-2.log_loss"' "$work/a/summary.json" || fail "summary metrics"
"$telos" run "$scenario" --seed 8 --out "$work/c" --set trial.time_limit_s=5 --quiet || fail "run c"
cmp -s "$work/a/trace.csv" "$work/c/trace.csv" && fail "a different seed gave the same trace"

# A typo in a key: one line naming file:line:column and the key, exit code 2, no output files.
sed 's/time_limit_s: 60/time_limt_s: 60/' "$scenario" > "$work/typo.yaml"
out=$("$telos" run "$work/typo.yaml" --out "$work/typo" 2>&1)
code=$?
[ $code -eq 2 ] || fail "typo: exit code $code"
echo "$out" | grep -q "typo.yaml:7:3: trial.time_limt_s: unknown key" || fail "typo message: $out"
[ -e "$work/typo/trace.csv" ] && fail "typo left a trace"

out=$("$telos" run "$scenario" --set inference.delta=0.9 --out "$work/d" 2>&1)
[ $? -eq 2 ] || fail "delta out of range accepted"
echo "$out" | grep -q -- "--set inference.delta: inference.delta" || fail "override message: $out"

out=$("$telos" validate "$src"/scenarios/paper/*.yaml 2>&1) || fail "validate: $out"
# 24 paper scenarios, the study's two training scenarios and the study file itself.
[ "$(echo "$out" | grep -c '^ok ')" -eq 27 ] || fail "validate did not check 27 files"
echo "$out" | grep -q '^ok .*study.yaml (study: 30 subjects, 1680 trials)$' || fail "study: $out"
"$telos" validate "$work/typo.yaml" > /dev/null 2>&1 && fail "validate accepted a typo"
echo "run CLI: all checks passed"
