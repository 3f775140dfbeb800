#!/bin/bash
# telos infer on a `telos hil` trace (telos hil against telos-fake-arm on 127.0.0.1, both
# bounded): infer recognises the trace by its header, takes every inference tick
# and gives, on each, the beliefs of all five estimators that the HIL run itself computed, text
# for text; its summary's estimator metrics are the HIL summary's, in the same order.
# Usage: infer_hil_trace_test.sh TELOS FAKE_ARM SOURCE_DIR
set -u
telos=$1
fake=$2
src=$3
. "$(dirname "$0")/fake_arm_harness.sh"

scenario="$src/scenarios/paper/task2-joystick.yaml"
start_fake_arm "$work/fake.log" --max-s 30
# On a loaded machine the pacer may stop the run early (exit 4, fell-behind): the trace up to
# there is still a HIL trace, which is all this needs.
timeout 30 "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --input sim --seed 1 \
  --duration 2 --out "$work/hil" --quiet > "$work/hil.out" 2>&1
code=$?
[ $code -eq 0 ] || [ $code -eq 4 ] || fail "telos hil exit code $code: $(cat "$work/hil.out")"
[ "$(wc -l < "$work/hil/trace.csv")" -ge 2 ] || fail "the HIL trace has no rows"

out=$("$telos" infer --goals "$scenario" "$work/hil/trace.csv" --out "$work/beliefs.csv" \
  --summary "$work/infer.json" --interface joystick) || fail "telos infer on a HIL trace: $out"
echo "$out" | grep -q "steps (a trace's inference ticks)" || fail "not read as a trace: $out"

/usr/bin/python3 - "$work/hil/trace.csv" "$work/beliefs.csv" "$work/hil/summary.json" \
  "$work/infer.json" <<'EOF' || fail "infer on the HIL trace differs from the HIL run"
import csv, json, sys
trace = list(csv.DictReader(open(sys.argv[1], newline="")))
beliefs = list(csv.DictReader(open(sys.argv[2], newline="")))
hil, infer = json.load(open(sys.argv[3])), json.load(open(sys.argv[4]))
estimators = [c[:-4] for c in trace[0] if c.endswith(".map")]
goals = [c[2:] for c in beliefs[0] if c.startswith("p_")]
ticks = trace[::10]
assert len(estimators) == 5, estimators
assert len(beliefs) == len(ticks) * len(estimators), (len(beliefs), len(ticks))
for i, tick in enumerate(ticks):
    for j, e in enumerate(estimators):
        row = beliefs[i * len(estimators) + j]
        assert row["estimator"] == e and row["t"] == tick["t"], (row, tick["t"])
        assert row["map"] == tick[e + ".map"], (i, e, row["map"], tick[e + ".map"])
        assert row["confidence"] == tick[e + ".confidence"], (i, e)
        for g in goals:
            assert row["p_" + g] == tick["%s.p.%s" % (e, g)], (i, e, g)
assert infer["infer"]["log_format"] == "trace" and infer["infer"]["steps"] == len(ticks)
keys = [k for k in hil["metrics"] if not k.startswith("task.")]
assert [k for k in infer["metrics"] if not k.startswith("task.")] == keys
for k in keys:
    a, b = hil["metrics"][k], infer["metrics"][k]
    assert a == b or (a != a and b != b), (k, a, b)
print("infer on a HIL trace: %d steps, %d estimators, %d metrics as the run's"
      % (len(ticks), len(estimators), len(keys)))
EOF
echo "infer_hil_trace: all checks passed"
