#!/bin/sh
# The telos tool loads no ROS 1 library and no Open MPI at start-up: no libros*, roscpp*,
# librosconsole*, libmpi, libopen-rte or libopen-pal among the shared objects the dynamic loader
# maps for it (ldd: the whole closure, not only the direct NEEDED entries). ROS runs in
# telos-ros; when it is given, the same check must find ROS there, so the pattern is seen to
# match what it looks for.
# Usage: no_ros_in_main_binary_test.sh TELOS [TELOS_ROS]
set -eu
telos=$1
ros_program=${2:-}
ros='libros|roscpp|librosconsole|librostime|libxmlrpcpp|libcpp_common'
mpi='libmpi[._]|libopen-rte|libopen-pal'

loaded=$(ldd "$telos")
if printf '%s\n' "$loaded" | grep -E "$ros|$mpi"; then
  echo "FAIL: $telos loads ROS or Open MPI (above); they belong in telos-ros and telos-mpi-sweep" >&2
  exit 1
fi
echo "ok: $telos loads $(printf '%s\n' "$loaded" | wc -l) shared objects, none of ROS or Open MPI"

if [ -n "$ros_program" ]; then
  if ! ldd "$ros_program" | grep -qE "$ros"; then
    echo "FAIL: $ros_program loads no ROS either: the check cannot see ROS" >&2
    exit 1
  fi
  echo "ok: $ros_program loads ROS"
fi
