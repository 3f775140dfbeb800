#!/bin/bash
# telos run: two runs with the same scenario and seed write byte-identical trace.csv and
# summary.json; a broken scenario fails with file:line:column and leaves no output behind;
# --set works in any position (in every command that has it), names its key once and lists
# valid goals; a study file is refused; the interface's dead zone and pressure thresholds are
# real scenario keys.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

scenario="$src/scenarios/paper/task2-joystick.yaml"
# The same command in two folders (summary.json records the command line, --out included).
mkdir -p "$work/one" "$work/two"
(cd "$work/one" && "$telos" run "$scenario" --seed 7 --out out --set trial.time_limit_s=5 --quiet) ||
  fail "run a"
(cd "$work/two" && "$telos" run "$scenario" --seed 7 --out out --set trial.time_limit_s=5 --quiet) ||
  fail "run b"
mv "$work/one/out" "$work/a"
mv "$work/two/out" "$work/b"
cmp -s "$work/a/trace.csv" "$work/b/trace.csv" || fail "trace.csv differs between identical runs"
cmp -s "$work/a/summary.json" "$work/b/summary.json" || fail "summary.json differs"
# Provenance: the command line, the --set values, the operator's goal; keys in documented order.
[ "$(jq -c .provenance.command "$work/a/summary.json")" = \
  "[\"telos\",\"run\",\"$scenario\",\"--seed\",\"7\",\"--out\",\"out\",\"--set\",\"trial.time_limit_s=5\",\"--quiet\"]" ] ||
  fail "provenance.command: $(jq -c .provenance.command "$work/a/summary.json")"
[ "$(jq -c .provenance.set "$work/a/summary.json")" = '{"trial.time_limit_s":"5"}' ] ||
  fail "provenance.set: $(jq -c .provenance.set "$work/a/summary.json")"
[ "$(jq -c .provenance.intent "$work/a/summary.json")" = \
  '{"goal":"cup_middle","changed":false,"changes":[]}' ] ||
  fail "provenance.intent: $(jq -c .provenance.intent "$work/a/summary.json")"
[ "$(jq -c 'keys_unsorted' "$work/a/summary.json")" = \
  '["scenario","source","scenario_hash","seed","version","status","interface","assistance","metrics","provenance"]' ] ||
  fail "summary key order: $(jq -c 'keys_unsorted' "$work/a/summary.json")"
[ "$(jq -r '.metrics | keys_unsorted | map(select(startswith("rbii-2.log_loss_at_"))) | join(" ")' \
  "$work/a/summary.json")" = "$(printf 'rbii-2.log_loss_at_%s ' 10 20 30 40 50 60 70 80 90 100 |
  sed 's/ $//')" ] || fail "progress curve keys out of order"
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
[ "$out" = "telos: --set inference.delta: expected a value in [0, 0.666667] for 3 goals, got 0.9" ] ||
  fail "override message (the key once, then what was expected): $out"

# --set takes one value wherever it stands: before the scenario, between, after.
"$telos" run --set trial.time_limit_s=5 "$scenario" --seed 7 --out "$work/e" --quiet ||
  fail "--set before the scenario"
cmp -s "$work/a/trace.csv" "$work/e/trace.csv" || fail "--set before the scenario: another trace"
"$telos" validate --set operator.goal=cup_right "$scenario" > /dev/null || fail "validate --set first"
# ... and so in every command that has it: the positional after --set is still the positional.
"$telos" infer --goals "$scenario" --set inference.delta=0.05 "$work/a/trace.csv" \
  --out "$work/set-infer.csv" > /dev/null || fail "infer --set before the log"
[ -s "$work/set-infer.csv" ] || fail "infer --set before the log wrote no beliefs"
"$telos" replay --set trial.time_limit_s=5 "$work/a/trace.csv" --no-references \
  --out "$work/set-replay.html" --quiet || fail "replay --set before the trace"
[ -s "$work/set-replay.html" ] || fail "replay --set before the trace wrote no page"
for cmd in fit fit-beta realism; do
  extra=()
  [ $cmd = fit ] && extra=(--params beta)
  [ $cmd = realism ] && extra=(--scenario "$scenario" --out "$work/set-$cmd")
  out=$("$telos" $cmd --goals "$scenario" "${extra[@]}" --set inference.delta=0.05 \
        "$work/missing-$cmd.csv" 2>&1)
  [ $? -eq 2 ] || fail "$cmd --set before the logs: $out"
  echo "$out" | grep -q "missing-$cmd.csv" || fail "$cmd --set swallowed the logs: $out"
done
# A bad goal lists the goals there are.
out=$("$telos" run --set operator.goal=cup_leftt "$scenario" --out "$work/f" 2>&1)
[ $? -eq 2 ] || fail "an unknown goal was accepted"
[ "$out" = "telos: --set operator.goal: no goal called 'cup_leftt'; expected one of: cup_left, cup_middle, cup_right" ] ||
  fail "unknown goal message: $out"
# A study file is not a scenario.
out=$("$telos" run "$src/scenarios/paper/study.yaml" --out "$work/g" 2>&1)
[ $? -eq 2 ] || fail "telos run accepted a study file"
echo "$out" | grep -q "study.yaml: this is a study file .*telos study" || fail "study file message: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "study file: more than one line: $out"
[ -e "$work/g" ] && fail "a study file given to run left an output folder"

# interface.dead_zone and the Sip-N-Puff thresholds are scenario keys: the defaults give the
# same trace as no key; other values change what the interface reads.
"$telos" run "$scenario" --seed 7 --set trial.time_limit_s=5 --set interface.dead_zone=0.05 \
  --out "$work/dz" --quiet || fail "dead_zone 0.05"
cmp -s "$work/a/trace.csv" "$work/dz/trace.csv" || fail "the default dead zone changed the trace"
"$telos" run "$scenario" --seed 7 --set trial.time_limit_s=5 --set interface.dead_zone=0.6 \
  --out "$work/dz6" --quiet || fail "dead_zone 0.6"
cmp -s "$work/a/trace.csv" "$work/dz6/trace.csv" && fail "a dead zone of 0.6 changed nothing"
sip="$src/scenarios/paper/task2-sip-n-puff.yaml"
sip_args=(--seed 3 --set trial.time_limit_s=5 --quiet)
"$telos" run "$sip" "${sip_args[@]}" --out "$work/s0" || fail "sip-n-puff"
"$telos" run "$sip" "${sip_args[@]}" --set interface.soft_threshold=0.002 \
  --set interface.dead_band_threshold=0.3 --set interface.hard_threshold=0.5 --out "$work/s1" ||
  fail "sip-n-puff with the default thresholds"
cmp -s "$work/s0/trace.csv" "$work/s1/trace.csv" || fail "the default thresholds changed the trace"
"$telos" run "$sip" "${sip_args[@]}" --set interface.soft_threshold=0.25 --out "$work/s2" ||
  fail "sip-n-puff with soft_threshold 0.25"
cmp -s "$work/s0/trace.csv" "$work/s2/trace.csv" && fail "soft_threshold 0.25 changed nothing"
out=$("$telos" validate "$sip" --set interface.hard_threshold=0.2 2>&1)
[ $? -eq 2 ] || fail "hard threshold below the dead band accepted"
echo "$out" | grep -q -- "--set interface.hard_threshold: expected 0 < soft_threshold < dead_band_threshold < hard_threshold < 1, got 0.002, 0.3, 0.2" ||
  fail "threshold order message: $out"
out=$("$telos" validate "$scenario" --set interface.soft_threshold=0.1 2>&1)
[ $? -eq 2 ] || fail "a pressure threshold on the joystick accepted"
echo "$out" | grep -q "not of the joystick" || fail "joystick threshold message: $out"

out=$("$telos" validate "$src"/scenarios/paper/*.yaml 2>&1) || fail "validate: $out"
# 24 paper scenarios, the study's two training scenarios and the study file itself.
[ "$(echo "$out" | grep -c '^ok ')" -eq 27 ] || fail "validate did not check 27 files"
echo "$out" | grep -q '^ok .*study.yaml (study: 30 subjects, 1680 trials)$' || fail "study: $out"
"$telos" validate "$work/typo.yaml" > /dev/null 2>&1 && fail "validate accepted a typo"
echo "run CLI: all checks passed"
