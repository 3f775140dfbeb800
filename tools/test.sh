#!/bin/bash
# Installs what is missing, builds a preset (default: "default") and runs its whole test suite,
# starting the services the tests need and stopping them afterwards.
# Usage: tools/test.sh [default|asan]
#
# ROS: the ROS bridge's tests need a ROS master on 127.0.0.1. With ROS_MASTER_URI set (as
# .ci/run does) that master is used; otherwise this script starts its own roscore on 127.0.0.1
# on the first free port from 11511 (not ROS's default 11311, so a developer's own roscore is
# never touched), with ROS_HOME in a scratch folder, and stops it by its PID however it exits.
set -euo pipefail
preset=${1:-default}
root=$(cd "$(dirname "$0")/.." && pwd)
cd "$root"
tools/build.sh "$preset"
export RC_PARAMS=${RC_PARAMS:-"seed=20261213 max_success=100"}
# No test reads or writes the user's plan cache (CMakePresets.json sets the same for ctest).
export TELOS_PLAN_CACHE=${TELOS_PLAN_CACHE:-"$root/build/$preset/test-plan-cache"}

roscore_pid=""
ros_scratch=""
stop_roscore() {
  if [ -n "$roscore_pid" ]; then
    kill -INT "$roscore_pid" 2> /dev/null || true
    for _ in $(seq 1 50); do kill -0 "$roscore_pid" 2> /dev/null || break; sleep 0.1; done
    kill -KILL "$roscore_pid" 2> /dev/null || true
    wait "$roscore_pid" 2> /dev/null || true
    roscore_pid=""
  fi
  [ -n "$ros_scratch" ] && rm -rf "$ros_scratch"
  ros_scratch=""
}
trap stop_roscore EXIT
trap 'exit 130' INT TERM

master_online() {
  ROS_MASTER_URI=$1 /usr/bin/python3 -c \
    'import rosgraph, sys; sys.exit(0 if rosgraph.is_master_online() else 1)' 2> /dev/null
}
port_free() {
  /usr/bin/python3 -c 'import socket, sys
s = socket.socket()
try:
    s.bind(("127.0.0.1", int(sys.argv[1])))
except OSError:
    sys.exit(1)' "$1"
}

if [ -z "${ROS_MASTER_URI:-}" ] && command -v roscore > /dev/null; then
  for port in $(seq 11511 11530); do
    port_free "$port" && break
  done
  ros_scratch=$(mktemp -d)
  export ROS_MASTER_URI="http://127.0.0.1:$port" ROS_IP=127.0.0.1 ROS_HOSTNAME=127.0.0.1
  export ROS_HOME="$ros_scratch"
  roscore -p "$port" > "$ros_scratch/roscore.log" 2>&1 &
  roscore_pid=$!
  for _ in $(seq 1 150); do
    master_online "$ROS_MASTER_URI" && break
    kill -0 "$roscore_pid" 2> /dev/null || break
    sleep 0.1
  done
  if master_online "$ROS_MASTER_URI"; then
    echo "ROS master for the tests: $ROS_MASTER_URI (roscore PID $roscore_pid)"
  else
    echo "roscore did not start on $ROS_MASTER_URI (the ROS tests will fail):" >&2
    cat "$ros_scratch/roscore.log" >&2 || true
  fi
fi
ctest --preset "$preset"
