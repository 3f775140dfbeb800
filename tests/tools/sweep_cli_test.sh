#!/bin/bash
# telos sweep on a real scenario: 1 and 2 threads store identical trials; a rerun resumes with
# nothing to do; the summary lists every cell.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
scenario="$src/scenarios/paper/task1-joystick.yaml"
args=(sweep "$scenario" --beta 0,4 --grid assistance.estimator=none,rbii-2 --trials 2
      --set trial.time_limit_s=4 --progress none)
"$telos" "${args[@]}" --threads 1 --db "$work/one.db" || fail "1 thread"
"$telos" "${args[@]}" --threads 2 --db "$work/two.db" || fail "2 threads"
dump() { sqlite3 "$1" "SELECT cell, trial, seed, status FROM trials ORDER BY cell, trial;
                       SELECT cell, trial, position, name, value FROM metrics ORDER BY cell, trial, position;"; }
[ "$(sqlite3 "$work/one.db" 'SELECT COUNT(*) FROM trials')" -eq 8 ] || fail "expected 4 cells x 2 trials"
[ "$(dump "$work/one.db")" == "$(dump "$work/two.db")" ] || fail "1 and 2 threads stored different trials"
sqlite3 "$work/one.db" "SELECT COUNT(DISTINCT value) FROM metrics WHERE name='rbii-2.log_loss'" | grep -qv '^1$' \
  || fail "every trial gave the same log-loss"
"$telos" "${args[@]}" --threads 2 --db "$work/one.db" || fail "rerun"
[ "$(sqlite3 "$work/one.db" 'SELECT COUNT(*) FROM trials')" -eq 8 ] || fail "the rerun duplicated trials"
out=$("$telos" sweep --summary "$work/one.db") || fail "summary"
echo "$out" | grep -q "rbii-2.log_loss" || fail "summary lacks rbii-2.log_loss"
out=$("$telos" sweep "$scenario" --beta 0,4 --grid inference.nonsense=1,2 --trials 1 --db "$work/bad.db" 2>&1) \
  && fail "an unknown swept key was accepted"
echo "$out" | grep -q "nonsense" || fail "unknown key message: $out"
echo "sweep CLI: all checks passed"
