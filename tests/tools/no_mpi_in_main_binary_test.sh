#!/bin/sh
# The telos tool loads no Open MPI at start-up: no libmpi, libopen-rte or libopen-pal among the
# shared objects the dynamic loader maps for it (ldd: the whole closure, not only the direct
# NEEDED entries). MPI sweeps run in telos-mpi-sweep; when it is given, the same check must find
# Open MPI there, so the pattern is seen to match what it looks for.
# Usage: no_mpi_in_main_binary_test.sh TELOS [TELOS_MPI_SWEEP]
set -eu
telos=$1
mpi_program=${2:-}
pattern='libmpi[._]|libopen-rte|libopen-pal'

loaded=$(ldd "$telos")
if printf '%s\n' "$loaded" | grep -E "$pattern"; then
  echo "FAIL: $telos loads Open MPI (above); MPI belongs in telos-mpi-sweep only" >&2
  exit 1
fi
echo "ok: $telos loads $(printf '%s\n' "$loaded" | wc -l) shared objects, none of Open MPI"

if [ -n "$mpi_program" ]; then
  if ! ldd "$mpi_program" | grep -qE "$pattern"; then
    echo "FAIL: $mpi_program loads no Open MPI either: the check cannot see MPI" >&2
    exit 1
  fi
  echo "ok: $mpi_program loads Open MPI"
fi
