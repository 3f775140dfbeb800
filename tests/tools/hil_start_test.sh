#!/bin/bash
# `telos hil` brings the arm to robot.start and guards collisions, against telos-fake-arm on
# 127.0.0.1:
#  1. an arm started 0.4 rad (j1) and 0.3 rad (j3) away from the start, with --no-move-to-start:
#     one line naming robot.start and the distance, exit code 2, no trace, and the arm never moved;
#  2. the same arm without the flag: it is moved at no more than 20 % of each joint's speed limit,
#     timing.json counts the move's ticks, and the trial's first trace row is at the start;
#  3. a wall 10 cm in front of the hand and a joystick held forward (a recorded device log,
#     --input log:FILE): the trace records collision events against the wall, the summary counts
#     them, and the arm is held still on zero commands.
# Every process is bounded (--max-s, --duration, timeout) and killed by its PID on every way out.
set -u
telos=$1
fake=$2
src=$3
. "$(dirname "$0")/fake_arm_harness.sh"

scenario="$src/scenarios/paper/task1-joystick.yaml"
away=(5.20469 2.92482 1.302 4.20319 1.4458 1.3233)  # Kinova home + 0.4 rad on j1, 0.3 on j3

# 1. Refused: nothing moves.
start_fake_arm "$work/fake1.out" --max-s 20 --start-joints "${away[@]}" --log "$work/fake1.csv"
out=$(timeout 20 "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --no-move-to-start \
  --duration 2 --status none --out "$work/refused" 2>&1)
code=$?
[ $code -eq 2 ] || fail "--no-move-to-start: exit code $code: $out"
[ "$(echo "$out" | wc -l)" -eq 1 ] || fail "--no-move-to-start: more than one line: $out"
echo "$out" | grep -q "robot.start: the arm is 0.400 rad from the start (more than 0.050 rad) and --no-move-to-start was given" ||
  fail "--no-move-to-start message: $out"
[ -e "$work/refused/trace.csv" ] && fail "--no-move-to-start wrote a trace"
compgen -G "$work/refused/trace.csv.tmp*" > /dev/null && fail "--no-move-to-start left a temporary trace"
kill -s TERM $fake_pid
wait $fake_pid
awk -F, 'NR > 1 && ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0) { bad = 1 }
  END { exit bad }' "$work/fake1.csv" || fail "the refused arm moved"

# 2. Moved to the start, slowly, then the trial.
start_fake_arm "$work/fake2.out" --max-s 40 --start-joints "${away[@]}" --log "$work/fake2.csv"
timeout 40 "$telos" hil "$scenario" --robot "udp://127.0.0.1:$port" --set planner.name=straight-line \
  --duration 1 --status none --realtime --out "$work/moved" > "$work/moved.out" 2>&1
code=$?
[ $code -eq 0 ] || fail "move to start: exit code $code: $(cat "$work/moved.out")"
grep -q "^hil: moving the arm to robot.start first" "$work/moved.out" ||
  fail "no word of the move: $(cat "$work/moved.out")"
move_ticks=$(jq -r .move_ticks "$work/moved/timing.json")
[ "$move_ticks" -gt 100 ] || fail "move_ticks $move_ticks"
[ "$(jq -r .kernel_ticks "$work/moved/timing.json")" -eq 100 ] || fail "trial ticks"
# The first trial row: every joint within 0.01 rad of Kinova's home pose (robot.start: home).
awk -F, -v home="4.80469 2.92482 1.002 4.20319 1.4458 1.3233" '
  NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  NR == 2 { split(home, h, " "); for (j = 1; j <= 6; j++) { d = $(c["q" j]) - h[j]
      if (d < 0) d = -d; if (d > 0.0105) bad = 1 } }
  END { exit bad }' "$work/moved/trace.csv" ||
  fail "the trial did not begin at the start: $(sed -n 2p "$work/moved/trace.csv" | cut -c1-120)"
# During the move (the first 90 % of its ticks once motion began), every joint within 20 % of
# its speed limit: 36°/s → 0.12566 rad/s on j1–j3, 48°/s → 0.16755 rad/s on j4–j6.
awk -F, -v n="$move_ticks" 'NR == 1 { next }
  { m = ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0) }
  m && !start { start = NR }
  start && NR < start + 0.9 * n { for (j = 0; j < 6; j++) { v = $(8 + j); if (v < 0) v = -v
      if (v > (j < 3 ? 0.125664 : 0.167552) + 1e-9) bad = 1 } }
  END { exit !(start && !bad) }' "$work/fake2.csv" || fail "the move was faster than 20 % of the limits"

# 3. A wall in front of the hand, the joystick held forward (+x).
sed 's|^  objects:|  objects:\n    - {name: wall, shape: box, size: [0.02, 0.8, 0.8], position: [0.32, -0.2, 0.4]}|' \
  "$scenario" > "$work/wall.yaml"
# The joystick held forward for the whole trial, as a recorded device log (--input log:FILE).
printf 't_s,x,y,twist,mode_button,pressure\n0,1,0,0,0,0\n3,1,0,0,0,0\n' > "$work/forward.csv"
start_fake_arm "$work/fake3.out" --max-s 20 --log "$work/fake3.csv"
timeout 20 "$telos" hil "$work/wall.yaml" --robot "udp://127.0.0.1:$port" \
  --input "log:$work/forward.csv" --set planner.name=straight-line \
  --set operator.goal=bottle_left --duration 3 --status none --realtime --out "$work/wall" \
  > "$work/wall.out" 2>&1
code=$?
[ $code -eq 0 ] || fail "wall run: exit code $code: $(cat "$work/wall.out")"
collisions=$(jq -r '.metrics["task.collisions"]' "$work/wall/summary.json")
[ "$collisions" -gt 20 ] || fail "task.collisions $collisions"
# Collision rows name the wall.
awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $(c["collision"]) == 1 { n++; if ($(c["collision_b"]) != "wall") bad = 1 }
  END { exit !(n > 20 && !bad) }' "$work/wall/trace.csv" || fail "collision rows"
[ "$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) c[$i] = i; next }
  $(c["collision"]) == 1 { n++ } END { print n + 0 }' "$work/wall/trace.csv")" -eq "$collisions" ] ||
  fail "the trace and the summary count different collisions"
# The arm, pushed on into the wall, got zero commands: it moved, then held still for over 1 s
# (100 driver ticks) on commands that were not the final stop (status bit 8 clear).
awk -F, 'NR == 1 { next }
  { m = ($8 != 0 || $9 != 0 || $10 != 0 || $11 != 0 || $12 != 0 || $13 != 0) }
  m { moved = 1; still = 0; next }
  moved && int($6 / 8) % 2 == 0 && $4 == 0 { if (++still > best) best = still }
  END { exit !(moved && best > 100) }' "$work/fake3.csv" ||
  fail "the arm was not held still at the wall"
echo "hil start and guard: all checks passed"
