#!/bin/bash
# telos sweep on a real scenario: 1 and 2 threads store identical trials; a rerun resumes with
# nothing to do; the summary counts the cells stored, shows a compact default set of metrics and
# what --metrics selects.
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
echo "$out" | head -1 | grep -q "  4 cells x 2 trials  " || fail "summary header: $(echo "$out" | head -1)"
# The compact default: 10 metrics per cell (% correct-confident of the four estimators, log-loss
# of the three that have one — not amnesic —, task completion, time and mode switches).
rows() { echo "$1" | awk '/^statuses/ { exit } NR > 3 && NF > 0' | wc -l; }
[ "$(rows "$out")" -eq 40 ] || fail "default summary: $(rows "$out") rows, expected 4 cells x 10"
echo "$out" | grep -q "rbii-2.uncertain_pct_at_40" && fail "the default summary is not compact"
# --metrics picks names and prefixes, in the order given, for the table and the CSV.
out=$("$telos" sweep --summary "$work/one.db" --metrics task.time_s,rbii-2.log_loss) || fail "--metrics"
[ "$(rows "$out")" -eq 8 ] || fail "--metrics a,b: $(rows "$out") rows, expected 8"
echo "$out" | awk 'NR == 4' | grep -q "task.time_s" || fail "--metrics order: $out"
csv=$("$telos" sweep --summary "$work/one.db" --metrics 'memory.*' --summary-csv -) || fail "--metrics csv"
[ "$(echo "$csv" | tail -n +2 | cut -d, -f4 | grep -vc '^memory\.')" -eq 0 ] || fail "csv: not only memory.*"
[ "$(echo "$csv" | tail -n +2 | wc -l)" -gt 8 ] || fail "memory.* selected too few metrics"
out=$("$telos" sweep --summary "$work/one.db" --metrics rbii-2.log_los 2>&1)
[ $? -eq 2 ] || fail "an unknown metric was accepted"
echo "$out" | grep -q "^telos: --metrics: no metric 'rbii-2.log_los' in the database; .*rbii-2.log_loss" ||
  fail "unknown metric message: $out"
# The header counts the cells stored, not the grid: shard 1 of 4 with one trial per cell stores
# trial 0 of cell 0 only.
"$telos" sweep "$scenario" --beta 0,4 --grid assistance.estimator=none,rbii-2 --trials 1 \
  --set trial.time_limit_s=2 --progress none --shard 1/4 --db "$work/part.db" > /dev/null || fail "shard"
out=$("$telos" sweep --summary "$work/part.db") || fail "summary of a shard"
echo "$out" | head -1 | grep -q "  1 cell (of a grid of 4) x 1 trials  " ||
  fail "partial summary header: $(echo "$out" | head -1)"
[ "$(echo "$out" | grep -c '^  cell ')" -eq 1 ] || fail "statuses of cells without trials: $out"
# --set takes one value, so the scenario may follow it.
"$telos" sweep --set trial.time_limit_s=2 "$scenario" --trials 1 --progress none \
  --db "$work/set.db" > /dev/null || fail "sweep --set before the scenario"
out=$("$telos" sweep "$scenario" --beta 0,4 --grid inference.nonsense=1,2 --trials 1 --db "$work/bad.db" 2>&1) \
  && fail "an unknown swept key was accepted"
echo "$out" | grep -q "nonsense" || fail "unknown key message: $out"
echo "sweep CLI: all checks passed"
