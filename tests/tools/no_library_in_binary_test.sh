#!/bin/sh
# A program loads none of a family of shared libraries at start-up: none of the shared objects
# the dynamic loader maps for it (ldd: the whole closure, not only the direct NEEDED entries)
# matches PATTERN. When OTHER is given (the program that does link the family), the same check
# must find it there, so the pattern is seen to match what it looks for.
# Usage: no_library_in_binary_test.sh WHAT PATTERN PROGRAM [OTHER]
#   e.g. no_library_in_binary_test.sh "Open MPI" 'libmpi[._]|libopen-rte' telos telos-mpi-sweep
set -eu
what=$1
pattern=$2
program=$3
other=${4:-}

loaded=$(ldd "$program")
if printf '%s\n' "$loaded" | grep -E "$pattern"; then
  echo "FAIL: $program loads $what (above); it belongs in ${other:-another program} only" >&2
  exit 1
fi
echo "ok: $program loads $(printf '%s\n' "$loaded" | wc -l) shared objects, none of $what"

if [ -n "$other" ]; then
  if ! ldd "$other" | grep -qE "$pattern"; then
    echo "FAIL: $other loads no $what either: the check cannot see $what" >&2
    exit 1
  fi
  echo "ok: $other loads $what"
fi
