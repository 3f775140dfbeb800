#!/bin/bash
# telos study on the paper's study file, small (2 subjects per group and interface, task 1):
# it writes the database, every figure and the claims table; the same plots and summaries as a
# sweep's work on it;
# two runs give the same database, report and figures; --report-only rewrites the same bytes;
# bad input and a failing report are clear errors.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
study="$src/scenarios/paper/study.yaml"
args=(study "$study" --subjects 2 --tasks 1 --threads 2 --progress none)
# Relative --out (the command is recorded in the report), so that a second run elsewhere makes
# the same command line.
out=$(cd "$work" && "$telos" "${args[@]}" --out a 2>&1) || fail "small study: $out"
echo "$out" | grep -q "8 subjects, 136 trials" || fail "expected 8 subjects x 17 trials: $out"
[ -f "$work/a/report.md" ] || fail "no report.md"
for f in fig6_correct_confident_pct_no_change fig6_correct_confident_pct_change \
         fig7_log_loss_no_change fig7_log_loss_change fig8_mean_log_loss \
         fig9_own_vs_other_beta fig10_task_no_change fig10_task_change; do
  [ -s "$work/a/figures/$f.png" ] || fail "missing figure $f.png"
  grep -q "figures/$f.png" "$work/a/report.md" || fail "report.md does not show $f.png"
done
for c in C1 C2 C3 C4 C5 C6 C7 C8 C9 C10 C11 C12 C13 C14 C15; do
  grep -q "^| $c | " "$work/a/report.md" || fail "claims table lacks $c"
done
grep -Eq '^\| C1 \|.*\| (holds|\*\*does not hold\*\*) \|$' "$work/a/report.md" || fail "C1 has no verdict"
db="$work/a/study.db"
[ "$(sqlite3 "$db" 'SELECT COUNT(*) FROM trials')" -eq 136 ] || fail "expected 136 stored trials"
[ "$(sqlite3 "$db" 'SELECT COUNT(*) FROM subjects')" -eq 8 ] || fail "expected 8 subjects"
[ "$(sqlite3 "$db" 'SELECT COUNT(*) FROM cross_log_loss')" -eq 64 ] || fail "expected 8 x 8 cross losses"
sqlite3 "$db" "SELECT COUNT(DISTINCT beta_star) FROM subjects" | grep -qv '^1$' || fail "one beta* for all"
# Determinism: a second run gives the same database (but for the sweep row's creation time),
# the same report and the same figures, byte for byte.
mkdir "$work/second"
out=$(cd "$work/second" && "$telos" "${args[@]}" --out a 2>&1) || fail "second small study: $out"
dump() { sqlite3 "$1" .dump | sed -E 's/[0-9]{4}-[0-9]{2}-[0-9]{2}T[0-9]{2}:[0-9]{2}:[0-9]{2}Z/TIME/'; }
[ "$(dump "$db")" = "$(dump "$work/second/a/study.db")" ] || fail "two runs: the databases differ"
cmp -s "$work/a/report.md" "$work/second/a/report.md" || fail "two runs: report.md differs"
for f in "$work/a/figures"/*.png; do
  cmp -s "$f" "$work/second/a/figures/$(basename "$f")" || fail "two runs: $(basename "$f") differs"
done
# The same plots and summaries as a sweep's work on it.
"$telos" sweep --summary "$db" | grep -q "rbii-2.log_loss" || fail "telos sweep --summary"
cp -r "$work/a/figures" "$work/figures-before"
cp "$work/a/report.md" "$work/report-before.md"
# (resuming is tested on a smaller study in tests/scenarios/study_test.cpp)
"$telos" study --report-only --out "$work/a" > /dev/null || fail "--report-only"
cmp -s "$work/a/report.md" "$work/report-before.md" || fail "report.md differs on a rerun"
for f in "$work/figures-before"/*.png; do
  cmp -s "$f" "$work/a/figures/$(basename "$f")" || fail "$(basename "$f") differs on a rerun"
done
# Errors: one line, exit 2 for bad input, 3 (database kept) for a failing report.
out=$("$telos" study "$study" --subjects 0 --out "$work/b" 2>&1); [ $? -eq 2 ] || fail "--subjects 0: $out"
echo "$out" | grep -q -- "--subjects" || fail "message for --subjects 0: $out"
out=$("$telos" study "$work/none.yaml" --out "$work/b" 2>&1); [ $? -eq 2 ] || fail "missing file"
"$telos" study --report-only --out "$work/a" --report-script "$work/none.py" > /dev/null 2>&1
[ $? -eq 3 ] || fail "a failing report script must exit 3"
[ -f "$db" ] || fail "the database is gone after a failing report"
echo "study CLI: all checks passed"
