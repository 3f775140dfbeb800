#!/bin/bash
# docs/your-data.md's worked example, run as written: the shell block after its
# "worked example" marker runs in a scratch folder that links the repository's tests/, hardware/,
# scenarios/ and tools/, with `telos` as the binary under test. Then checks what the page says
# of the results: a labelled summary of five estimators, mine.csv's beliefs byte for byte those
# of session.csv, the trace's inference with run's estimator metrics, and a plot.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

awk '/<!-- worked example/ {on = 1; next} on && /^```sh/ {inside = 1; next}
     inside && /^```/ {exit} inside {print}' "$src/docs/your-data.md" > "$work/example.sh"
[ "$(wc -l < "$work/example.sh")" -ge 8 ] || fail "no worked example found in docs/your-data.md"
for d in tests hardware scenarios tools; do ln -s "$src/$d" "$work/$d"; done
mkdir -p "$work/bin"
ln -s "$telos" "$work/bin/telos"
(cd "$work" && PATH="$work/bin:$PATH" MPLBACKEND=Agg PYTHONDONTWRITEBYTECODE=1 \
  bash -e example.sh > "$work/output.txt" 2>&1) || { cat "$work/output.txt"; fail "the example failed"; }

jq -e '.status == "labelled" and .interface == "joystick"' "$work/session.json" > /dev/null ||
  fail "session.json: $(jq -c '{status, interface}' "$work/session.json")"
for e in amnesic memory rbii-1 rbii-2 rbii-2-adaptive; do
  jq -e --arg k "$e.correct_confident_pct" '.metrics[$k] | type == "number"' \
    "$work/session.json" > /dev/null || fail "session.json has no $e metrics"
done
jq -e '.provenance.intent.changed and .provenance.intent.changes[0].goal == "B"' \
  "$work/session.json" > /dev/null || fail "session.json intent: $(jq -c .provenance.intent "$work/session.json")"
cmp -s "$work/beliefs.csv" "$work/mine-beliefs.csv" || fail "--columns changed the beliefs"
jq -n --argjson r "$(cat "$work/run/summary.json")" --argjson i "$(cat "$work/run-infer.json")" \
  '[$r.metrics | to_entries[] | select(.key | startswith("task.") | not) |
    select($i.metrics[.key] != .value)] | length == 0' | grep -qx true ||
  fail "the trace's inference differs from the run's metrics"
[ -n "$(ls "$work/plots")" ] || fail "no plot"
grep -q "rbii-2-adaptive" "$work/output.txt" || fail "no estimator table printed"
echo "docs/your-data.md worked example: all checks passed"
