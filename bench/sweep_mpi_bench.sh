#!/bin/sh
# Trials per second of `telos sweep` with the toy trial (tests/scenarios/sweep): the thread pool
# with 1 and 2 threads against mpirun with 2 and 3 ranks (1 and 2 workers of one thread each;
# rank 0 only hands out work and writes). Everything stays on this machine (shared memory,
# mpirun's channel on lo). Each configuration runs TRIALS and 2 x TRIALS trials; the difference
# cancels the start-up (mpirun, MPI_Init, opening the database), so the per-trial figure is the
# marginal cost of a trial, and the MPI overhead per trial is (mpirun-np=2 - threads=1).
#   bench/sweep_mpi_bench.sh [BUILD_DIR] [TRIALS_PER_CELL] [DELAY_US]
set -eu
build=${1:-build/default}
per_cell=${2:-100}
delay=${3:-0}
cli=$build/tests/scenarios/sweep/telos_sweep_cli
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "toy: scenario" > "$work/toy.yaml"
local_mca="--mca btl self,vader --mca oob_tcp_if_include lo --mca btl_vader_single_copy_mechanism none --mca mpi_yield_when_idle 1"

seconds() {  # trials_per_cell, command...
  n=$1
  shift
  rm -f "$work"/b.db*
  start=$(date +%s.%N)
  TELOS_TOY_DELAY_US=$delay "$@" "$work/toy.yaml" --delta 0:0.5:3 --beta 0:10:3 \
    --grid assistance.estimator=none,rbii-1 --trials "$n" --progress none --db "$work/b.db" \
    >/dev/null
  end=$(date +%s.%N)
  echo "$end - $start" | bc -l
}

run() {  # label, command...
  label=$1
  shift
  t1=$(seconds "$per_cell" "$@")
  t2=$(seconds $((2 * per_cell)) "$@")
  echo "$label $t1 $t2" | awk -v n=$((18 * per_cell)) '{ d = $3 - $2; printf "%-14s start-up %6.3f s   %8.1f trials/s   %7.1f us/trial\n", $1, $2 - d, n / d, 1e6 * d / n }'
}

echo "toy trial (paper metrics, ~90 per trial), delay ${delay} us, $((18 * per_cell)) / $((36 * per_cell)) trials; $(nproc) cores"
run threads=1 "$cli" sweep --threads 1
run threads=2 "$cli" sweep --threads 2
for np in 2 3; do
  # shellcheck disable=SC2086
  run "mpirun-np=$np" mpirun --allow-run-as-root --oversubscribe -np $np $local_mca "$cli" sweep
done
