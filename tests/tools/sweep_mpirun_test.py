#!/usr/bin/python3
"""`mpirun -np 2 telos sweep …` with the real `telos` tool, which links no MPI: every rank hands
the command over to telos-mpi-sweep beside it, and the sweep runs over the two ranks with the
rows of a single-process run; a bad argument still gives rank 0's one line and exit status 2.
Everything stays on this machine (shared memory between the ranks, loopback for mpirun).

Usage: sweep_mpirun_test.py TELOS MPIRUN SOURCE_DIR WORKDIR. Exit 77 (skipped) when mpirun
cannot start a program at all (a sanitizer build)."""

import os
import shutil
import sqlite3
import subprocess
import sys

TELOS, MPIRUN, SOURCE, WORKDIR = sys.argv[1:5]
LOCAL = ["--allow-run-as-root", "--oversubscribe", "--mca", "btl", "self,vader",
         "--mca", "oob_tcp_if_include", "lo", "--mca", "btl_vader_single_copy_mechanism", "none"]
SCENARIO = os.path.join(SOURCE, "scenarios", "paper", "task2-joystick.yaml")
# Two cells of two short trials: seconds, not minutes.
SWEEP = [SCENARIO, "--beta", "1,10", "--trials", "2", "--seed", "5", "--progress", "none",
         "--set", "trial.time_limit_s=3"]


def run(cmd):
    return subprocess.run(cmd, capture_output=True, text=True, check=False, cwd=WORKDIR,
                          timeout=120)


def rows(db):
    con = sqlite3.connect(db)
    out = [r for t in ("cells", "trials", "metrics") for r in con.execute(f"SELECT * FROM {t}")]
    con.close()
    return sorted(out, key=repr)


def fail(message, result):
    print(f"FAIL: {message}\nstdout:\n{result.stdout}\nstderr:\n{result.stderr}")
    sys.exit(1)


def main():
    shutil.rmtree(WORKDIR, ignore_errors=True)
    os.makedirs(WORKDIR)
    single = run([TELOS, "sweep", *SWEEP, "--threads", "1", "--db", "single.db"])
    if single.returncode != 0:
        fail("the single-process sweep failed", single)
    ranks = run([MPIRUN, *LOCAL, "-np", "2", TELOS, "sweep", *SWEEP, "--db", "mpi.db"])
    if ranks.returncode != 0 and os.environ.get("TELOS_SANITIZED") == "1":
        print("skipped: mpirun cannot start a sanitized program here")
        sys.exit(77)
    if ranks.returncode != 0:
        fail("mpirun -np 2 telos sweep failed", ranks)
    if "4 trials run, 0 already stored, 4 of 4 in mpi.db (2 MPI ranks)" not in ranks.stdout:
        fail("the sweep did not run over 2 MPI ranks", ranks)
    if rows(os.path.join(WORKDIR, "mpi.db")) != rows(os.path.join(WORKDIR, "single.db")):
        fail("2 MPI ranks stored other rows than one process", ranks)
    bad = run([MPIRUN, *LOCAL, "-np", "2", TELOS, "sweep", SCENARIO, "--trials", "0"])
    expected = "--trials: expected a whole number >= 1, got 0"
    if bad.returncode == 0 or bad.stderr.count(expected) != 1:
        fail(f"a bad argument under mpirun should print '{expected}' once", bad)
    print("ok: mpirun -np 2 telos sweep runs in telos-mpi-sweep with the single-process rows")


if __name__ == "__main__":
    main()
