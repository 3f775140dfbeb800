#!/bin/bash
# Every way out of `telos hil` stops the arm: SIGINT, SIGTERM and SIGHUP to a real `telos hil`
# child against telos-fake-arm on 127.0.0.1. For each signal: the exit code is 128 + the
# signal's number (130, 143, 129); trace.csv, summary.json and timing.json are complete (no
# trace.csv.tmp left) with the status `interrupted`; the fake arm applied stop commands (its exit
# counters and its log's stopped status bit), and the stop, not its watchdog, ended the motion.
# Every process is bounded (--max-s, --duration, timeout) and killed by its PID on every way out.
set -u
telos=$1
fake=$2
src=$3
. "$(dirname "$0")/fake_arm_harness.sh"

scenario="$src/scenarios/paper/task1-joystick.yaml"
for sig in INT TERM HUP; do
  case $sig in INT) expected=130 ;; TERM) expected=143 ;; HUP) expected=129 ;; esac
  dir="$work/$sig"
  mkdir -p "$dir"
  start_fake_arm "$dir/fake.out" --max-s 30 --realtime --log "$dir/fake.csv"
  # Straight-line references: no OMPL plan inside a paced tick, so a loaded machine does not
  # make the run fall behind before the signal comes.
  "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --input sim --seed 1 \
    --set planner.name=straight-line --duration 20 --status none --realtime --out "$dir/out" \
    > "$dir/hil.out" 2>&1 &
  hil_pid=$!
  pids+=($hil_pid)
  # Wait until the trial runs (the trace grows past 50 rows: the stop-signal handlers are
  # installed before the trace is opened), then signal it mid-trial. Start-up takes long on a
  # loaded machine, so the bound is generous; a signal sent before the handlers would kill the
  # process instead of testing them, so a run that does not get there fails here.
  running=0
  for _ in $(seq 1 1200); do
    tmp=$(compgen -G "$dir/out/trace.csv.tmp*" | head -n 1 || true)
    [ -n "$tmp" ] && [ "$(wc -l < "$tmp")" -gt 50 ] && running=1 && break
    kill -0 $hil_pid 2> /dev/null || break
    sleep 0.05
  done
  [ $running -eq 1 ] || fail "SIG$sig: the trial did not get 50 ticks in: $(cat "$dir/hil.out")"
  sleep 0.5
  kill -s "$sig" $hil_pid
  timeout 10 tail --pid=$hil_pid -f /dev/null || fail "SIG$sig: telos hil did not end"
  wait $hil_pid
  code=$?
  [ $code -eq $expected ] || fail "SIG$sig: exit code $code, expected $expected: $(cat "$dir/hil.out")"
  for f in trace.csv summary.json timing.json; do
    [ -s "$dir/out/$f" ] || fail "SIG$sig: no $f"
  done
  compgen -G "$dir/out/trace.csv.tmp*" > /dev/null && fail "SIG$sig: a temporary trace left behind"
  [ "$(jq -r .status "$dir/out/summary.json")" = interrupted ] ||
    fail "SIG$sig: summary status $(jq -r .status "$dir/out/summary.json")"
  [ "$(jq -r .status "$dir/out/timing.json")" = interrupted ] ||
    fail "SIG$sig: timing status $(jq -r .status "$dir/out/timing.json")"
  [ "$(jq -r .commands.stop "$dir/out/timing.json")" -eq 3 ] || fail "SIG$sig: stop count"
  # The trace holds every tick the controller ran, and it ran for a while.
  ticks=$(jq -r .kernel_ticks "$dir/out/timing.json")
  [ "$ticks" -gt 50 ] && [ "$ticks" -lt 2000 ] || fail "SIG$sig: $ticks ticks"
  [ "$(( $(wc -l < "$dir/out/trace.csv") - 1 ))" -eq "$ticks" ] || fail "SIG$sig: trace rows"
  grep -q "^hil: interrupted (signal " "$dir/hil.out" || fail "SIG$sig: $(cat "$dir/hil.out")"
  # Let the fake arm apply the stops for a few ticks, then end it to read its counters.
  sleep 0.2
  kill -s TERM $fake_pid
  wait $fake_pid
  exit_json=$(tail -1 "$dir/fake.out")
  [ "$(echo "$exit_json" | jq -r .driver.stop_commands)" -ge 1 ] ||
    fail "SIG$sig: the arm applied no stop command: $exit_json"
  echo "$exit_json" | jq -e '.final.velocity | all(. == 0)' > /dev/null ||
    fail "SIG$sig: the arm still moves: $exit_json"
  # The motion ended by the stop command: the first still tick after the last moving one holds
  # the stop (status bit 8) and not the watchdog (bit 1). A watchdog trip earlier in the trial (a
  # loaded machine delaying one of telos's commands past the arm's 20 ms watchdog, after which
  # the next command moves it again) is the pacing's matter, not the signal's.
  awk -F, 'NR > 1 { m = ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0)
      if (m) { last = NR; first_still = "" } else if (last && first_still == "") first_still = $6 }
    END { exit !(last && first_still != "" && int(first_still / 8) % 2 == 1 &&
                 first_still % 2 == 0) }' "$dir/fake.csv" ||
    fail "SIG$sig: the watchdog, not a stop command, stopped the arm: $exit_json"
  # The log: a tick that moved, later ticks holding the stop (status bit 8, zero velocity).
  awk -F, 'NR > 1 { m = ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0)
      if (m) moved = 1; if (int($6 / 8) % 2 == 1 && !m) stopped = 1; if (stopped && m) bad = 1 }
    END { exit !(moved && stopped && !bad) }' "$dir/fake.csv" ||
    fail "SIG$sig: the fake arm's log shows no motion then a held stop"
done
echo "hil signals: all checks passed"
