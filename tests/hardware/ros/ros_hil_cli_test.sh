#!/bin/bash
# telos hil --robot ros:PREFIX against telos-fake-kinova-driver, through a real ROS master on
# 127.0.0.1 (ROS_MASTER_URI from the environment: tools/test.sh and .ci/run start one):
#  1. the README's default scenario (task 2, joystick) at 10 Hz feedback (kinova-ros's default
#     feedback_publish_rate), no faults: the trial ends like
#     `telos run` of the same scenario, overrides and seed (same status; task time within
#     max(1 s, 10 %); rbii-2's correct-confident % within 10 points), and the last command the
#     driver received is zero velocity;
#  2. the driver stops publishing: exit 4, missing-state, files written, last command zero;
#  3. the driver dies: exit 4, driver-unreachable;
#  4. the master dies (a private roscore on another port, killed by its PID): exit 4,
#     driver-unreachable naming the master, and the driver's last command is zero;
#  5. a recorded /joy stream replayed through the real topic drives the trial to goal-reached;
#  6. bad input (robot URL, missing joy mapping) is one line and exit code 2.
# Usage: ros_hil_cli_test.sh CASE TELOS FAKE_DRIVER JOY_REPLAY SOURCE_DIR, CASE one of
# match silent dead master joy bad (one ctest each, so that each stays within ~15 s).
# Every child is bounded in time and killed by its PID on every way out. The driver and telos hil
# ask for SCHED_FIFO (--realtime), so that other load on the machine does not make them lose ticks.
set -u
case_name=$1
telos=$2
fake=$3
replay=$4
src=$5
work=$(mktemp -d)
pids=()
cleanup() {
  [ -f "$work/fake4.pid" ] && pids+=("$(cat "$work/fake4.pid")")
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; wait "$p" 2> /dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

/usr/bin/python3 -c 'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' ||
  fail "no ROS master answers at ${ROS_MASTER_URI:-(ROS_MASTER_URI unset)}: this test needs one" \
    "on 127.0.0.1 (tools/test.sh and .ci/run start it)"

ns="/telos_cli_$$"
# Starts a fake driver under namespace $1 with the given flags; waits (up to 60 s, however loaded
# the machine) for its "ready" line. Like every `telos hil` below it runs with --realtime: paced
# at 100 Hz, a process at normal priority on a loaded machine loses ticks (telos hil then
# reports, correctly, an overrun or fell-behind fault; the driver moves the arm less, so the
# trial takes longer than `telos run`'s).
start_driver() {
  local prefix=$1 log=$2
  shift 2
  "$fake" --prefix "$prefix" --realtime "$@" > "$log" 2>&1 &
  pids+=($!)
  driver_pid=$!
  for _ in $(seq 1 600); do
    grep -q '"event":"ready"' "$log" && return 0
    kill -0 "$driver_pid" 2> /dev/null || break
    sleep 0.1
  done
  fail "the fake driver did not start: $(cat "$log")"
}
# The driver's exit line, after SIGTERM.
driver_exit() {
  local log=$1
  kill -TERM "$driver_pid" 2> /dev/null
  wait "$driver_pid" 2> /dev/null
  grep '"event":"exit"' "$log" | tail -1
}

scenario="$src/scenarios/paper/task1-joystick.yaml"
sets=(--set operator.goal=bottle_left --set operator.params.beta_true=20
      --set operator.params.tremor_sd=0 --set operator.params.magnitude_noise_sd=0)

# 1. The README's default scenario (task 2, joystick) with 10 Hz feedback and no faults.
case_match() {
local default_scenario="$src/scenarios/paper/task2-joystick.yaml"
local careful=(--set operator.params.beta_true=20 --set operator.params.tremor_sd=0
               --set operator.params.magnitude_noise_sd=0)
"$telos" run "$default_scenario" --seed 1 "${careful[@]}" --out "$work/run" --quiet ||
  fail "telos run"
start_driver "$ns/a_driver" "$work/fake1.log" --rate-hz 10 --max-s 40
timeout 40 "$telos" hil "$default_scenario" --robot "ros:$ns/a_driver" --seed 1 "${careful[@]}" \
  --duration 25 --realtime --out "$work/hil" > "$work/hil.out" 2>&1
code=$?
[ $code -eq 0 ] || fail "telos hil exit code $code: $(cat "$work/hil.out")"
for f in trace.csv summary.json timing.json; do [ -s "$work/hil/$f" ] || fail "hil wrote no $f"; done
[ "$(jq -r .status "$work/run/summary.json")" = goal-reached ] || fail "telos run did not complete"
[ "$(jq -r .status "$work/hil/summary.json")" = goal-reached ] ||
  fail "hil status $(jq -r .status "$work/hil/summary.json")"
jq -n --argjson run "$(cat "$work/run/summary.json")" --argjson hil "$(cat "$work/hil/summary.json")" '
  ($run.metrics["task.time_s"]) as $tr | ($hil.metrics["task.time_s"]) as $th |
  ($run.metrics["rbii-2.correct_confident_pct"]) as $cr |
  ($hil.metrics["rbii-2.correct_confident_pct"]) as $ch |
  (($th - $tr) | fabs) <= ([1.0, 0.1 * $tr] | max) and (($ch - $cr) | fabs) <= 10' |
  grep -qx true || fail "metrics out of tolerance: task time, rbii-2 correct-confident %: run" \
    "$(jq -c '.metrics | [.["task.time_s"], .["rbii-2.correct_confident_pct"]]' "$work/run/summary.json")," \
    "hil $(jq -c '.metrics | [.["task.time_s"], .["rbii-2.correct_confident_pct"]]' "$work/hil/summary.json");" \
    "hil timing $(jq -c . "$work/hil/timing.json" | head -c 600)"
jq -e '.ros.joint_states > 0 and .ros.predicted_states > 0' "$work/hil/timing.json" > /dev/null ||
  fail "timing.json has no ros section with predictions: $(cat "$work/hil/timing.json")"
grep -q "^hil: completed" "$work/hil.out" || fail "no HIL status line: $(cat "$work/hil.out")"
exit_line=$(driver_exit "$work/fake1.log")
echo "$exit_line" | jq -e '.last_command_zero == true' > /dev/null ||
  fail "the driver's last command was not zero: $exit_line"
}

# 2. The driver goes silent 1.5 s after its first command (still subscribed).
case_silent() {
start_driver "$ns/b_driver" "$work/fake2.log" --rate-hz 10 --stop-publishing-after-s 1.5 --max-s 30
timeout 30 "$telos" hil "$scenario" --robot "ros:$ns/b_driver" --seed 1 "${sets[@]}" \
  --duration 20 --realtime --out "$work/silent" > "$work/silent.out" 2>&1
code=$?
[ $code -eq 4 ] || fail "silent driver: exit code $code: $(cat "$work/silent.out")"
grep -q "^hil: missing-state" "$work/silent.out" || fail "silent status: $(cat "$work/silent.out")"
for f in trace.csv summary.json timing.json; do [ -s "$work/silent/$f" ] || fail "silent: no $f"; done
exit_line=$(driver_exit "$work/fake2.log")
echo "$exit_line" | jq -e '.last_command_zero == true' > /dev/null ||
  fail "silent: the driver's last command was not zero: $exit_line"
}

# 3. The driver dies 1.5 s after its first command.
case_dead() {
start_driver "$ns/c_driver" "$work/fake3.log" --rate-hz 10 --die-after-s 1.5 --max-s 30
timeout 30 "$telos" hil "$scenario" --robot "ros:$ns/c_driver" --seed 1 "${sets[@]}" \
  --duration 20 --realtime --out "$work/dead" > "$work/dead.out" 2>&1
code=$?
[ $code -eq 4 ] || fail "dead driver: exit code $code: $(cat "$work/dead.out")"
grep -q "^hil: driver-unreachable" "$work/dead.out" || fail "dead status: $(cat "$work/dead.out")"
grep -q "^ros: the driver disconnected" "$work/dead.out" || fail "dead: $(cat "$work/dead.out")"
jq -r .status "$work/dead/summary.json" | grep -q "^failed: hil: driver-unreachable" ||
  fail "dead summary: $(jq -r .status "$work/dead/summary.json")"
}

# 4. The master dies: a private roscore on its own port, killed by its PID 1 s into the run.
case_master() {
# A port the kernel has just found free (not one derived from the PID, which may be taken).
port=$(/usr/bin/python3 -c 'import socket
s = socket.socket()
s.bind(("127.0.0.1", 0))
print(s.getsockname()[1])')
mkdir -p "$work/roshome"
(
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOME="$work/roshome"
  export ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
  exec roscore -p "$port" > "$work/core.log" 2>&1
) &
core_pid=$!
pids+=($core_pid)
online=0
for _ in $(seq 1 300); do
  ROS_MASTER_URI="http://127.0.0.1:$port" /usr/bin/python3 -c \
    'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' && online=1 && break
  kill -0 "$core_pid" 2> /dev/null || break
  sleep 0.1
done
[ $online -eq 1 ] || fail "the private roscore did not start on port $port: $(cat "$work/core.log")"
(
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_HOME="$work/roshome"
  start_driver "/m1n6s200_driver" "$work/fake4.log" --rate-hz 10 --max-s 30
  echo "$driver_pid" > "$work/fake4.pid"
  timeout 30 "$telos" hil "$scenario" --robot ros:m1n6s200_driver --seed 1 "${sets[@]}" \
    --duration 20 --realtime --out "$work/nomaster" > "$work/nomaster.out" 2>&1 &
  hil_pid=$!
  # Once the run drives the arm (however long telos took to start), 1 s more, then the master dies.
  for _ in $(seq 1 300); do
    grep -q '"event":"commanded"' "$work/fake4.log" && break
    sleep 0.1
  done
  sleep 1
  kill -INT "$core_pid"
  wait "$hil_pid"
  echo "code $?" >> "$work/nomaster.out"
  driver_exit "$work/fake4.log" > "$work/fake4.exit"
) || fail "master test: $(cat "$work/nomaster.out" 2> /dev/null)"
grep -q "^code 4" "$work/nomaster.out" || fail "master died: $(cat "$work/nomaster.out")"
grep -q "^hil: driver-unreachable" "$work/nomaster.out" || fail "master: $(cat "$work/nomaster.out")"
grep -q "^ros: the master stopped answering" "$work/nomaster.out" ||
  fail "master: no message: $(cat "$work/nomaster.out")"
jq -e '.last_command_zero == true' "$work/fake4.exit" > /dev/null ||
  fail "master died: the driver's last command was not zero: $(cat "$work/fake4.exit")"
}

# 5. A recorded /joy stream (tests/hardware/ros/joy_task1_bottle_left.rec, made by
# make_joy_recording.py from `telos run` of case 1) through the real topic, gamepad mapping.
case_joy() {
start_driver "$ns/e_driver" "$work/fake5.log" --rate-hz 10 --max-s 40
"$replay" "$src/tests/hardware/ros/joy_task1_bottle_left.rec" --topic "$ns/joy" --wait-s 20 \
  > "$work/replay.log" 2>&1 &
pids+=($!)
timeout 40 "$telos" hil "$scenario" --robot "ros:$ns/e_driver" --input "ros:$ns/joy" \
  --map "$src/hardware/ros/mappings/gamepad.joy" --seed 1 --set operator.goal=bottle_left \
  --duration 20 --realtime --out "$work/joy" > "$work/joy.out" 2>&1
code=$?
[ $code -eq 0 ] || fail "joy replay: exit code $code: $(cat "$work/joy.out")"
[ "$(jq -r .status "$work/joy/summary.json")" = goal-reached ] ||
  fail "joy replay did not complete the trial: $(jq -r .status "$work/joy/summary.json")"
[ "$(jq '.metrics["task.mode_switches"]' "$work/joy/summary.json")" = 2 ] ||
  fail "joy replay: mode switches $(jq '.metrics["task.mode_switches"]' "$work/joy/summary.json")"
exit_line=$(driver_exit "$work/fake5.log")
echo "$exit_line" | jq -e '.last_command_zero == true' > /dev/null ||
  fail "joy: the driver's last command was not zero: $exit_line"
}

# 6. Bad input: one line, exit code 2, before anything joins the graph.
case_bad() {
out=$("$telos" hil "$scenario" --robot "ros:9bad" --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "bad ROS prefix accepted: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "bad prefix: more than one line: $out"
out=$("$telos" hil "$scenario" --robot "ros:m1n6s200_driver" --input ros:/joy --out "$work/bad" 2>&1)
[ $? -eq 2 ] || fail "missing joy mapping accepted: $out"
echo "$out" | grep -q "needs --map" || fail "missing map message: $out"
}

case "$case_name" in
  match | silent | dead | master | joy | bad) "case_$case_name" ;;
  *) fail "unknown case '$case_name'" ;;
esac
echo "ROS hil CLI ($case_name): all checks passed"
