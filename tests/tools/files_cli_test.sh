#!/bin/bash
# How telos reads its inputs and writes its outputs (README "Input and output files"):
# --out to /dev/stdout, a FIFO or a character device is written through and never replaced; a
# directory is refused with one line; a failed command leaves nothing it started; every input is
# read once (a pipe works), capped in size, and may start with a UTF-8 byte order mark; reading
# commands leave a sweep database untouched.
set -u
telos=$1
src=$2
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
cd "$work" || exit 1
scenario="$src/scenarios/paper/task2-joystick.yaml"
cat > goals.yaml <<'YAML'
goals:
  - {name: A, position: [0.4, 0.2, 0.0]}
  - {name: B, position: [0.4, -0.3, 0.0]}
YAML
printf 't,x,y,z,vx,vy,vz,mode,goal\n0,0,0,0,0.1,0.05,0,translation,A\n0.1,0.01,0.005,0,0.1,0.05,0,translation,A\n' > log.csv
header="t,estimator,map,confidence,p_A,p_B,beta_mean"
infer=("$telos" infer --goals goals.yaml log.csv)

# /dev/stdout: the beliefs, then the table, in that order, whether stdout is a pipe or a file.
out=$("${infer[@]}" --out /dev/stdout) || fail "infer --out /dev/stdout"
[ "$(printf '%s\n' "$out" | head -1)" = "$header" ] || fail "stdout: $(printf '%s\n' "$out" | head -1)"
printf '%s\n' "$out" | grep -q '^2 steps' || fail "stdout lost the table"
echo "first line" > captured.txt
"${infer[@]}" --out /dev/stdout >> captured.txt || fail "infer --out /dev/stdout >> file"
[ "$(sed -n 2p captured.txt)" = "$header" ] || fail "appended stdout: $(sed -n 1,2p captured.txt)"
[ "$(head -1 captured.txt)" = "first line" ] || fail "the file behind stdout was replaced"
grep -q '^2 steps' captured.txt || fail "the table went missing behind the beliefs"

# A FIFO is written through and stays a FIFO.
mkfifo pipe
cat pipe > from_pipe.csv &
reader=$!
"${infer[@]}" --out pipe > /dev/null || fail "infer --out FIFO"
wait "$reader"
[ -p pipe ] || fail "the FIFO was replaced"
[ "$(head -1 from_pipe.csv)" = "$header" ] || fail "FIFO contents: $(head -1 from_pipe.csv)"

# A character device (a private copy of the null device's node, never the system's own).
if mknod null c 1 3 2> /dev/null; then
  "${infer[@]}" --out null --summary null > /dev/null 2>&1
  [ -c null ] || fail "the character device was replaced"
  "${infer[@]}" --out null > /dev/null || fail "infer --out a character device"
  [ -c null ] || fail "the character device was replaced"
fi

# A directory: one line naming it, exit 2, nothing written.
mkdir folder
msg=$("${infer[@]}" --out folder 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "directory target: exit $rc"
[ "$msg" = "telos: folder: is a directory; expected a file path" ] || fail "directory: $msg"
[ -z "$(ls folder)" ] || fail "something was written into the directory"

# A failing --summary leaves no --out behind (and no temporary).
msg=$("${infer[@]}" --out beliefs.csv --summary missing/summary.json 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "bad --summary: exit $rc ($msg)"
[ ! -e beliefs.csv ] || fail "--out was left behind by a failed --summary"
ls | grep -q 'tmp' && fail "a temporary was left behind: $(ls)"

# A run whose summary cannot be written leaves no trace (nor trace.csv.tmp).
mkdir -p runout/summary.json
msg=$("$telos" run "$scenario" --out runout --set trial.time_limit_s=1 --quiet 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "run with summary.json a folder: exit $rc ($msg)"
[ "$(ls runout)" = "summary.json" ] || fail "run left behind: $(ls runout)"

# Inputs: read once (a pipe works), refused when endless, a byte order mark accepted everywhere.
out=$(cat "$scenario" | "$telos" validate /dev/stdin) || fail "validate /dev/stdin: $out"
[ "$out" = "ok /dev/stdin" ] || fail "validate /dev/stdin: $out"
msg=$(timeout 20 "$telos" validate /dev/zero 2>&1)
rc=$?
[ "$rc" -eq 2 ] || fail "validate /dev/zero: exit $rc"
[ "$msg" = "telos: /dev/zero: the file is larger than 16 MiB, the most telos reads from an input of this kind" ] ||
  fail "validate /dev/zero: $msg"
bom=$(printf '\xEF\xBB\xBF')
{ printf '%s' "$bom"; cat "$scenario"; } > bom_scenario.yaml
"$telos" validate bom_scenario.yaml > /dev/null || fail "a scenario with a BOM"
{ printf '%s' "$bom"; cat goals.yaml; } > bom_goals.yaml
{ printf '%s' "$bom"; cat log.csv; } > bom_log.csv
"${infer[@]}" --out plain.csv > /dev/null || fail "infer without BOM"
"$telos" infer --goals bom_goals.yaml bom_log.csv --out bom.csv > /dev/null || fail "infer with BOMs"
cmp -s plain.csv bom.csv || fail "a BOM changed the beliefs"

# Reading commands open a sweep database read-only: summary and merge leave it as it was.
mkdir db
"$telos" sweep "$scenario" --trials 1 --set trial.time_limit_s=1 --progress none \
  --db db/s.db > /dev/null || fail "sweep"
before=$(ls -l --time-style=full-iso db; sha256sum db/s.db)
chmod -R a-w db
"$telos" sweep --summary db/s.db > /dev/null || fail "sweep --summary on a read-only database"
"$telos" merge merged.db db/s.db > /dev/null || fail "merge from a read-only database"
chmod -R u+w db
after=$(ls -l --time-style=full-iso db; sha256sum db/s.db)
[ "$before" = "$after" ] || fail "a reading command changed the database folder"
echo "ok"
