# Sourced by the `telos hil` tests: a scratch folder, cleanup by PID on every way out, and a
# telos-fake-arm started on a free 127.0.0.1 port. Needs $fake (the fake arm's path).
work=$(mktemp -d)
pids=()
cleanup() {
  for p in "${pids[@]}"; do kill "$p" 2> /dev/null; wait "$p" 2> /dev/null; done
  rm -rf "$work"
}
trap cleanup EXIT
fail() { echo "FAIL: $*"; exit 1; }

# Starts a fake arm on a free port with the given flags, its stdout in $1; sets $port once it
# listens (waiting up to 60 s, however loaded the machine) and $fake_pid.
start_fake_arm() {
  local log=$1
  shift
  "$fake" --port 0 "$@" > "$log" 2>&1 &
  fake_pid=$!
  pids+=($fake_pid)
  port=""
  for _ in $(seq 1 600); do
    port=$(head -1 "$log" | sed -n 's/.*"event":"listening","port":\([0-9]*\).*/\1/p')
    [ -n "$port" ] && return 0
    kill -0 "$fake_pid" 2> /dev/null || break
    sleep 0.1
  done
  fail "the fake arm did not start: $(cat "$log")"
}
