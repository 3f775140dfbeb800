#!/bin/bash
# telos study on the paper's study file, small (2 subjects per group and interface, task 1):
# it writes the database, every figure and the claims table; the same plots and summaries as a
# sweep's work on it;
# two runs give the same database, report and figures; --report-only rewrites the same bytes;
# a constant paired difference reads "no variance", time-limit trials are counted, the
# explanations follow the data; the robustness runs are listed and reported;
# bad input and a failing report are clear errors.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
# The paper's study with its subjects under the boltzmann model and without the calibrated
# model's parameters (the population whose small study has the censored trials and constant
# differences checked below); scenario files stay the paper's.
study="$work/study-boltzmann.yaml"
sed -e 's/^    model: correlated$/    model: boltzmann/' \
    -e '/# The calibrated correlated model/,/square_gate: 1/d' \
    -e "s|scenario: \"\(.*\)-{interface}.yaml\"|scenario: \"$src/scenarios/paper/\1-{interface}.yaml\"|" \
    "$src/scenarios/paper/study.yaml" > "$study"
args=(study "$study" --subjects 2 --tasks 1 --threads 2 --progress lines --no-robustness)
# Relative --out (the command is recorded in the report), so that a second run elsewhere makes
# the same command line.
out=$(cd "$work" && "$telos" "${args[@]}" --out a 2>&1) || fail "small study: $out"
echo "$out" | grep -q "8 subjects, 136 trials" || fail "expected 8 subjects x 17 trials: $out"
# --progress lines: one line per trained and per finished subject, with the rate and an ETA.
[ "$(echo "$out" | grep -Ec '^study: (trained )?subject [0-9]/8 \([a-z0-9-]+\): [0-9]+ trials run, [0-9.]+ trials/s, ETA ([0-9hms]+|--)$')" -eq 16 ] ||
  fail "expected 16 progress lines with an ETA: $out"
[ -f "$work/a/report.md" ] || fail "no report.md"
for f in fig6_correct_confident_pct_no_change fig6_correct_confident_pct_change \
         fig7_log_loss_no_change fig7_log_loss_change fig8_mean_log_loss \
         fig9_own_vs_other_beta fig10_task_no_change fig10_task_change; do
  [ -s "$work/a/figures/$f.png" ] || fail "missing figure $f.png"
  grep -q "figures/$f.png" "$work/a/report.md" || fail "report.md does not show $f.png"
done
for c in C1 C2 C3 C4 C5 C6 C7 C8 C9 C10 C11 C12 C13 C14 C15 C16; do
  grep -q "^| $c | " "$work/a/report.md" || fail "claims table lacks $c"
done
grep -Eq '^\| C1 \|.*\| test \| (holds|\*\*[a-z0-9 ]+\*\*) \|' "$work/a/report.md" || fail "C1 has no verdict"
grep -q "^## Out of scope" "$work/a/report.md" || fail "no scope section"
grep -q "Fig. 11 and Table 1" "$work/a/report.md" || fail "the scope does not name Fig. 11 / Table 1"
db="$work/a/study.db"
# Mode switches of the joystick cells: the same number in every pair (0 in this small study),
# so the paired test has no variance; the report says so instead of printing p < 0.001.
grep -E '^\| C12 \|' "$work/a/report.md" | grep -q "p no variance" || fail "C12: no 'no variance'"
# Censored trials: the report's count of time-limit trials equals the database's.
limits=$(sqlite3 "$db" "SELECT COUNT(*) FROM trials t JOIN cells c ON c.cell = t.cell AND
  c.key = 'study.stage' WHERE t.status = 'time-limit' AND c.value IN ('rbii-1', 'rbii-2')")
[ "$limits" -ge 1 ] || fail "expected a time-limit trial in stage two of the small study"
counted=$(grep -E '^\| (novice|end-user) \|' "$work/a/report.md" | awk -F'|' '{split($11, a, "/"); s += a[2]} END {print s}')
[ "$counted" -eq "$limits" ] || fail "report counts $counted time-limit trials, database $limits"
grep -E '^\| C13 \|' "$work/a/report.md" | grep -q "1 rbii-1" || fail "C13 does not show its censored trial"
# ... and the explanation names the trial that decides it, as the database has it.
limited=$(sqlite3 "$db" "SELECT s.value FROM trials t JOIN cells s ON s.cell = t.cell AND
  s.key = 'study.subject' JOIN cells g ON g.cell = t.cell AND g.key = 'study.stage'
  WHERE t.status = 'time-limit' AND g.value = 'rbii-1' LIMIT 1")
grep -q "time-limit trial(s) (1 rbii-1: $limited task1 .* (rbii-1)) are left out" "$work/a/report.md" ||
  fail "no censoring explanation naming $limited"
# Figures: 200 dpi PNG by default (read back from the file), --format and --dpi otherwise.
/usr/bin/python3 -c "
import sys; from PIL import Image
im = Image.open(sys.argv[1]); assert round(im.info['dpi'][0]) == 200, im.info
assert im.size == (1600, 680), im.size  # Fig. 9: 8.0 x 3.4 inches
" "$work/a/figures/fig9_own_vs_other_beta.png" || fail "fig9 is not 200 dpi"
mkdir "$work/svg" && cp "$db" "$work/svg/study.db"
"$telos" study --report-only --no-robustness --out "$work/svg" --format svg > /dev/null || fail "--format svg"
head -c 5 "$work/svg/figures/fig8_mean_log_loss.svg" | grep -q '<?xml' || fail "fig8 is not SVG"
grep -q "figures/fig8_mean_log_loss.svg" "$work/svg/report.md" || fail "the report does not show the SVG"
grep -q "n = 2" "$work/svg/figures/fig10_task_change.svg" || fail "fig10 does not state n"
# Significance marks (*, **, *** or n.s.) above the cells the claims' tests decide (C8, C11, C12).
marks() { grep -o '<text[^>]*>[^<]*</text>' "$work/svg/figures/$1.svg" |
          grep -c '>\(\*\{1,3\}\|n\.s\.\)</text>'; }
[ "$(marks fig10_task_change)" -ge 1 ] || fail "fig10 shows no significance marks"
[ "$(marks fig9_own_vs_other_beta)" -ge 1 ] || fail "fig9 shows no significance marks"
mkdir "$work/dpi" && cp "$db" "$work/dpi/study.db"
"$telos" study --report-only --no-robustness --out "$work/dpi" --dpi 100 > /dev/null || fail "--dpi 100"
/usr/bin/python3 -c "
import sys; from PIL import Image
im = Image.open(sys.argv[1]); assert round(im.info['dpi'][0]) == 100, im.info
assert im.size == (800, 340), im.size
" "$work/dpi/figures/fig9_own_vs_other_beta.png" || fail "--dpi 100: fig9 is not 100 dpi"
out=$("$telos" study --report-only --out "$work/svg" --format gif 2>&1); [ $? -eq 2 ] || fail "--format gif"
echo "$out" | grep -q -- "--format: expected png, pdf or svg" || fail "message for --format gif: $out"
# The explanations are computed from the data: change the data, and they change.
mkdir "$work/changed"
cp "$db" "$work/changed/study.db"
sqlite3 "$work/changed/study.db" "UPDATE metrics SET value = value + 40 WHERE name = 'rbii-2.correct_confident_pct'"
"$telos" study --report-only --no-robustness --out "$work/changed" > /dev/null || fail "report on changed data"
why() { sed -n '/^### Where the simulation disagrees/,/^## /p' "$1"; }
[ -n "$(why "$work/a/report.md")" ] || fail "no explanations"
[ "$(why "$work/a/report.md")" != "$(why "$work/changed/report.md")" ] || fail "explanations ignore the data"
grep -E '^\* \*\*C2\*\*' "$work/a/report.md" | grep -q "novice, sip-n-puff" || fail "C2's text names no cell"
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
out=$("$telos" study "$study" --progress dots --out "$work/b" 2>&1); [ $? -eq 2 ] || fail "--progress dots"
echo "$out" | grep -q "expected auto, bar, lines or none" || fail "message for --progress dots: $out"
"$telos" study --report-only --out "$work/a" --report-script "$work/none.py" > /dev/null 2>&1
[ $? -eq 3 ] || fail "a failing report script must exit 3"
[ -f "$db" ] || fail "the database is gone after a failing report"
# Robustness: a study file with a robustness section runs its variants (a second seed and one
# λ, stage one only) beside the study, lists them in the database and reports a table.
sed -e '/^robustness:/,$d' -e "s|\"\([a-z0-9]*-{interface}.yaml\)\"|\"$src/scenarios/paper/\1\"|" \
    "$study" > "$work/robust.yaml"
printf 'robustness:\n  seeds: [1, 2]\n  memory_cost_scale: [30]\n' >> "$work/robust.yaml"
out=$("$telos" study "$work/robust.yaml" --subjects 1 --tasks 1 --threads 2 --progress bar \
      --out "$work/r" 2>&1) || fail "robust study: $out"
# --progress bar: the sweep's bar, with trials done / total and an ETA.
echo "$out" | tr '\r' '\n' | grep -Eq '^\[#+\]  68/68 trials \(100.0%\) .* ETA ' || fail "no progress bar: $out"
echo "$out" | grep -q "robustness: 2 runs, 112 trials" || fail "expected 2 runs (68 + 44 trials): $out"
[ -f "$work/r/robustness/seed-2/study.db" ] && [ -f "$work/r/robustness/lambda-30/study.db" ] ||
  fail "robustness databases missing"
grep -q "^## Robustness" "$work/r/report.md" || fail "no robustness section"
grep -q "| seed 1, λ 100, κ 2 | seed 2 | λ 30, κ 2 | robust? |" "$work/r/report.md" ||
  fail "robustness table header: $(grep -A2 '^## Robustness' "$work/r/report.md")"
[ "$(grep -cE '^\| C[0-9]+ \| .* \| (robust: holds in all|holds at no setting|holds here|fails here).* \|$' \
     "$work/r/report.md")" -eq 16 ] || fail "robustness table lacks a claim's summary"
grep -q "^Build: " "$work/r/report.md" || fail "the report does not name the build"
grep -q -- "--subjects 1 --tasks 1 --threads 2 --progress bar --out $work/r" "$work/r/report.md" ||
  fail "the report does not give the actual command line"
echo "study CLI: all checks passed"
