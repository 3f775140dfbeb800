#!/bin/bash
# telos hil against telos-fake-arm on 127.0.0.1:
#  1. no faults: the trial ends like `telos run` of the same scenario, overrides and seed — same
#     status and completion, task time and rbii-2's correct-confident % within tolerances (below);
#  2. the driver killed after 1 s: exit code 4, a status naming the unreachable driver, and
#     trace.csv, summary.json and timing.json still written;
#  3. a joystick through evdev (a FIFO of input_event records) drives the interface, and its
#     loss reads as neutral and is recorded;
#  4. bad input (URL, mapping file, a study file) is one line and exit code 2;
# and: a status line per second when stdout is not a terminal, overruns as a count against their
# threshold, udp://localhost and --set before the scenario work, no driver on udp://[::1] prints
# only the failure.
# Every fake arm is bounded by --max-s and killed by its PID on every way out.
set -u
telos=$1
fake=$2
src=$3
. "$(dirname "$0")/fake_arm_harness.sh"

scenario="$src/scenarios/paper/task1-joystick.yaml"
sets=(--set operator.goal=bottle_left --set operator.params.beta_true=20
      --set operator.params.tremor_sd=0 --set operator.params.magnitude_noise_sd=0)

"$telos" run "$scenario" --seed 1 "${sets[@]}" --out "$work/run" --quiet || fail "telos run"

# 1. No faults. --duration bounds the trial well below the test's timeout.
start_fake_arm "$work/fake1.log" --max-s 25
timeout 30 "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --input sim --seed 1 \
  "${sets[@]}" --duration 20 --out "$work/hil" > "$work/hil.out" 2>&1
code=$?
[ $code -eq 0 ] || fail "telos hil exit code $code: $(cat "$work/hil.out")"
for f in trace.csv summary.json timing.json; do
  [ -s "$work/hil/$f" ] || fail "hil wrote no $f"
done
metric() { jq -r ".metrics[\"$2\"]" "$1/summary.json"; }
run_status=$(jq -r .status "$work/run/summary.json")
hil_status=$(jq -r .status "$work/hil/summary.json")
[ "$run_status" = goal-reached ] || fail "telos run: $run_status"
[ "$hil_status" = "$run_status" ] || fail "status: run $run_status, hil $hil_status"
[ "$(metric "$work/hil" task.completed)" = "$(metric "$work/run" task.completed)" ] ||
  fail "task completion differs"
# Task time: the arm moves one or two ticks after the command that moves it (the state the
# controller sees lags the command by one driver tick plus the phase between two free-running
# 100 Hz loops), and the operator closes its loop over that lagging arm, so small delays add up
# over the approach: within max(1 s, 10 %) of telos run.
# rbii-2's correct-confident %: the same inputs shifted by a tick or two; within 10 points.
jq -n --argjson run "$(cat "$work/run/summary.json")" --argjson hil "$(cat "$work/hil/summary.json")" '
  ($run.metrics["task.time_s"]) as $tr | ($hil.metrics["task.time_s"]) as $th |
  ($run.metrics["rbii-2.correct_confident_pct"]) as $cr |
  ($hil.metrics["rbii-2.correct_confident_pct"]) as $ch |
  (($th - $tr) | fabs) <= ([1.0, 0.1 * $tr] | max) and (($ch - $cr) | fabs) <= 10' \
  | grep -qx true ||
  fail "metrics out of tolerance: run time $(metric "$work/run" task.time_s) s," \
    "cc $(metric "$work/run" rbii-2.correct_confident_pct) %; hil time" \
    "$(metric "$work/hil" task.time_s) s, cc $(metric "$work/hil" rbii-2.correct_confident_pct) %"
[ "$(jq -r .status "$work/hil/timing.json")" = completed ] || fail "timing.json status"
grep -q "^hil: completed" "$work/hil.out" || fail "no HIL status line: $(cat "$work/hil.out")"
# The trace has the columns of telos run, the collision guard's included.
[ "$(head -1 "$work/hil/trace.csv")" = "$(head -1 "$work/run/trace.csv")" ] ||
  fail "trace header differs from telos run's"

# The run printed a status line per second of the trial (not a terminal: whole lines), with the
# time, mode, MAP goal and confidence, alpha and the link, and its overruns as a count.
status_lines=$(grep -c '^t [0-9.]* s  mode [a-z-]*  rbii-2 [a-z_]* C [0-9.]*  alpha [0-9.]*  link ' "$work/hil.out")
completed_s=$(jq -r '.kernel_ticks' "$work/hil/timing.json")
[ "$status_lines" -eq $(( (completed_s + 99) / 100 )) ] ||
  fail "expected one status line per second of $completed_s ticks, got $status_lines: $(head -3 "$work/hil.out")"
grep -q '^t 0.00 s  mode translation  rbii-2 ' "$work/hil.out" || fail "first status line: $(head -1 "$work/hil.out")"
grep -q '^hil: completed.* overruns (> 1 ms late) of [0-9]* ticks, \(within\|more than\) the 5 % allowed$' "$work/hil.out" ||
  fail "overruns are not a count against the threshold: $(grep '^hil:' "$work/hil.out")"

# udp://localhost:PORT (a name of the loopback) and --set before the scenario; --status none.
start_fake_arm "$work/fake-local.log" --max-s 10
timeout 15 "$telos" hil --set operator.goal=bottle_left "$scenario" --robot "udp://localhost:$port" \
  --duration 1 --status none --out "$work/local" > "$work/local.out" 2>&1 || fail "localhost: $(cat "$work/local.out")"
grep -q "^hil: completed.* 100 ticks on udp://127.0.0.1:$port" "$work/local.out" ||
  fail "localhost run: $(cat "$work/local.out")"
grep -q '^t ' "$work/local.out" && fail "--status none printed status lines"

# No driver on [::1]: only the failure, one line, no table of zeros; exit code 4.
out=$(timeout 15 "$telos" hil "$scenario" --robot "udp://[::1]:$port" --duration 5 --out "$work/none" 2>&1)
code=$?
[ $code -eq 4 ] || fail "no driver: exit code $code: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "no driver: more than the failure: $out"
echo "$out" | grep -q "^hil: \(no-driver\|driver-unreachable\).*udp://\[::1\]:$port" || fail "no driver: $out"

# 2. The driver dies after 1 s.
start_fake_arm "$work/fake2.log" --max-s 10 --die-after-s 1
timeout 20 "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --input sim --seed 1 \
  "${sets[@]}" --duration 8 --out "$work/dead" > "$work/dead.out" 2>&1
code=$?
[ $code -eq 4 ] || fail "driver killed: exit code $code: $(cat "$work/dead.out")"
grep -q "^hil: driver-unreachable" "$work/dead.out" || fail "status: $(cat "$work/dead.out")"
for f in trace.csv summary.json timing.json; do
  [ -s "$work/dead/$f" ] || fail "killed driver: no $f"
done
jq -r .status "$work/dead/summary.json" | grep -q "^failed: hil: driver-unreachable" ||
  fail "summary status: $(jq -r .status "$work/dead/summary.json")"

# 3. A real input device through evdev: `struct input_event` records (x86-64 layout: timeval,
# type, code, value) through a FIFO. Full forward deflection for ~1 s, then the writer goes away
# (like an unplugged device): the interface moved the arm while the device was there, the input
# then reads as neutral, the run records the fault and goes on to --duration.
cat > "$work/joy.map" << 'MAP'
device joystick
axis x     ABS_X  -32768 32767
axis y     ABS_Y  -32768 32767
axis twist ABS_RZ -32768 32767
button mode BTN_TRIGGER
MAP
mkfifo "$work/joy"
exec 3<> "$work/joy"  # this shell holds the only writer; children do not inherit it (3>&-)
python3 -c 'import struct, sys
sys.stdout.buffer.write(struct.pack("<qqHHi", 0, 0, 3, 0, 32767) + struct.pack("<qqHHi", 0, 0, 0, 0, 0))' >&3
start_fake_arm "$work/fake3.log" --max-s 10 3>&-
"$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --input "evdev:$work/joy" \
  --map "$work/joy.map" --seed 1 "${sets[@]}" --duration 2.5 --out "$work/joy-out" \
  > "$work/joy.out" 2>&1 3>&- &
hil_pid=$!
pids+=($hil_pid)
sleep 1
exec 3>&-
wait $hil_pid
code=$?
[ $code -eq 0 ] || fail "evdev run: exit code $code: $(cat "$work/joy.out")"
grep -q "^hil: completed.*input-device" "$work/joy.out" || fail "evdev status: $(cat "$work/joy.out")"
grep -q "^input: .*end-of-file" "$work/joy.out" || fail "evdev fault message: $(cat "$work/joy.out")"
[ "$(jq -r .status "$work/joy-out/summary.json")" = time-limit ] || fail "evdev summary status"
# Columns by name: some early tick commands motion, the last tick none; y_t is operator.goal.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  { m = 0; for (k = 1; k <= 6; k++) { v = $(c["uh_" substr("vxvyvzwxwywz", 2 * k - 1, 2)]);
      if (v != 0) m = 1 }
    if (m) moved = 1; last = m; if ($(c["true_goal"]) != "bottle_left") bad = 1 }
  END { exit !(moved && !last && !bad) }' "$work/joy-out/trace.csv" ||
  fail "evdev trace: no motion while the device was there, motion after, or a wrong y_t"

# 4. Bad input: one line, exit code 2, before anything is sent.
out=$("$telos" hil "$src/scenarios/paper/study.yaml" --robot "udp://127.0.0.1:1" --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "hil accepted a study file: $out"
echo "$out" | grep -q "this is a study file" || fail "study file message: $out"
out=$("$telos" hil "$scenario" --robot "udp://::1:5" --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "IPv6 without brackets accepted: $out"
echo "$out" | grep -q "needs brackets" || fail "IPv6 without brackets: $out"
out=$("$telos" hil "$scenario" --robot "tcp://127.0.0.1:1" --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "bad URL accepted: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "bad URL: more than one line: $out"
out=$("$telos" hil "$scenario" --robot "udp://127.0.0.1:1" --input evdev:/dev/null \
  --map "$work/missing.map" --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "missing map accepted: $out"
echo "$out" | grep -q "missing.map" || fail "missing map message: $out"
echo "hil CLI: all checks passed"
