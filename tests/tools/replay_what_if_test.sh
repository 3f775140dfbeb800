#!/bin/bash
# telos replay --db on a study trial with --set: a what-if. The stored trial is re-run and
# checked first; then the trial runs again with the --set values on top of its own, so a --set
# of a value the study drew for the subject wins, and the command names each stored value it
# replaced. A scenario file that is not the study's is still an error, --set or not.
#
# Usage: replay_what_if_test.sh TELOS SOURCE_DIR
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

# A copy of the paper's scenario files (one of them is changed below) and beside them a study of
# one novice on the joystick (few trials).
cp -r "$src/scenarios/paper" "$work/paper"
cp "$src/tests/tools/one_novice_study.yaml" "$work/paper/"
study="$work/paper/one_novice_study.yaml"
"$telos" study "$study" --threads 2 --progress none --no-report --no-robustness \
  --out "$work/study" > /dev/null || fail "study"
db="$work/study/study.db"
# A stage-one (unassisted) joystick trial of a novice: its cell holds the subject's drawn
# operator parameters.
cell=$(sqlite3 "$db" "SELECT a.cell FROM cells a JOIN cells b ON b.cell = a.cell
  JOIN cells c ON c.cell = a.cell WHERE a.key = 'study.stage' AND a.value = 'teleop'
  AND b.key = 'interface.type' AND b.value = 'joystick' AND c.key = 'study.group'
  AND c.value = 'novice' ORDER BY a.cell LIMIT 1")
[ -n "$cell" ] || fail "no novice joystick stage-one trial in the study"
key=operator.params.magnitude_noise_sd
stored=$(sqlite3 "$db" "SELECT value FROM cells WHERE cell = $cell AND key = '$key'")
[ -n "$stored" ] || fail "cell $cell stores no $key"
beta_true=$(sqlite3 "$db" "SELECT value FROM cells WHERE cell = $cell AND key = 'operator.params.beta_true'")
[ -n "$beta_true" ] || fail "cell $cell stores no drawn beta_true"

replay() {  # replay NAME ARGS...: the page, the kept trial and stderr in $work/NAME*
  local name=$1
  shift
  "$telos" replay --db "$db" --cell "$cell" --trial 0 --scenario "$study" --quiet \
    --out "$work/$name.html" --trial-out "$work/$name" "$@" 2> "$work/$name.err"
}

# Without --set: the stored trial, and nothing replaced.
replay plain || fail "replay of the stored trial: $(cat "$work/plain.err")"
[ ! -s "$work/plain.err" ] || fail "a plain replay printed: $(cat "$work/plain.err")"

# A drawn value replaced: the --set wins, the command says which stored value it replaced, the
# title says what-if, and the trial is another one than the stored.
replay noise --set "$key=0" --set operator.params.beta_true=9 ||
  fail "what-if replay: $(cat "$work/noise.err")"
[ "$(wc -l < "$work/noise.err")" -eq 2 ] || fail "expected two lines on stderr: $(cat "$work/noise.err")"
grep -qxF "telos replay: --set $key=0 replaces the stored trial's $key=$stored" "$work/noise.err" ||
  fail "no line naming the replaced $key ($stored): $(cat "$work/noise.err")"
grep -qxF "telos replay: --set operator.params.beta_true=9 replaces the stored trial's operator.params.beta_true=$beta_true" \
  "$work/noise.err" || fail "no line naming the replaced beta_true: $(cat "$work/noise.err")"
grep -q "<title>study [0-9a-f]* · cell $cell (.*) · trial 0 · seed [0-9]* · what if $key=0, operator.params.beta_true=9</title>" \
  "$work/noise.html" || fail "title: $(grep -o '<title>[^<]*</title>' "$work/noise.html")"
cmp -s "$work/plain/trace.csv" "$work/noise/trace.csv" && fail "the what-if trace is the stored trial's"
hash() { sed -n 's/.*"scenario_hash": *"\([0-9a-f]*\)".*/\1/p' "$1"; }
[ -n "$(hash "$work/noise/summary.json")" ] || fail "no scenario_hash in the what-if summary"
[ "$(hash "$work/plain/summary.json")" != "$(hash "$work/noise/summary.json")" ] ||
  fail "the what-if summary has the stored trial's scenario hash"

# A value the trial does not store (its time limit): a what-if too, nothing replaced.
replay short --set trial.time_limit_s=2 || fail "what-if time limit: $(cat "$work/short.err")"
[ ! -s "$work/short.err" ] || fail "nothing was replaced, yet: $(cat "$work/short.err")"
rows=$(($(wc -l < "$work/short/trace.csv") - 1))
[ "$rows" -le 201 ] || fail "a 2 s what-if wrote $rows rows"

# A scenario file changed since the study: the stored trial no longer ends as stored, which is an
# error before any what-if runs (exit 2, one line).
scenario=$(sqlite3 "$db" "SELECT value FROM cells WHERE cell = $cell AND key = 'study.scenario'")
sed -i 's/^\(  *time_limit_s:\).*/\1 3/' "$work/paper/$scenario"
grep -q "time_limit_s: 3" "$work/paper/$scenario" || fail "could not change $scenario"
out=$("$telos" replay --db "$db" --cell "$cell" --trial 0 --scenario "$study" --quiet \
  --out "$work/changed.html" --set "$key=0" 2>&1)
[ $? -eq 2 ] || fail "a changed scenario file must exit 2: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "expected one line: $out"
echo "$out" | grep -q "cell $cell trial 0 re-ran to" || fail "message for a changed file: $out"
echo "replay what-if: all checks passed"
