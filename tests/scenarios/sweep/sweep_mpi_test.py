#!/usr/bin/python3
"""`telos sweep` under `mpirun` (the toy scenario loader): the same `cells`, `trials` and `metrics`
rows as a single-process run whatever the rank count, resuming after a worker aborted the job,
and one-line refusals. Everything stays on this machine: shared memory between the ranks
(btl self,vader) and the loopback interface for mpirun's own channel.

Exit status 77 (ctest: skipped) when mpirun cannot start the tool at all in a sanitizer build."""

import argparse
import os
import shutil
import sqlite3
import subprocess
import sys
import unittest

ARGS = None
GRID = ["--delta", "0:0.5:3", "--beta", "0:10:3", "--grid", "assistance.estimator=none,rbii-1",
        "--trials", "3", "--seed", "11", "--progress", "none"]  # 18 cells x 3 = 54 trials
LOCAL = ["--mca", "btl", "self,vader", "--mca", "oob_tcp_if_include", "lo",
         "--mca", "btl_vader_single_copy_mechanism", "none", "--mca", "mpi_yield_when_idle", "1"]


def mpirun(ranks, *argv, env=None):
    cmd = [ARGS.mpirun, "--allow-run-as-root", "--oversubscribe", "-np", str(ranks), *LOCAL,
           ARGS.telos, "sweep", *argv]
    return subprocess.run(cmd, capture_output=True, text=True, check=False, cwd=ARGS.workdir,
                          env={**os.environ, **(env or {})}, timeout=90)


def plain(*argv):
    return subprocess.run([ARGS.telos, "sweep", *argv], capture_output=True, text=True,
                          check=False, cwd=ARGS.workdir, timeout=60)


def dump(db):
    con = sqlite3.connect(db)
    rows = []
    for table, order in (("cells", "cell, axis"), ("trials", "cell, trial"),
                         ("metrics", "cell, trial, position")):
        rows += [(table, *r) for r in con.execute(f"SELECT * FROM {table} ORDER BY {order}")]
    con.close()
    return rows


def path(name):
    return os.path.join(ARGS.workdir, name)


class MpiSweep(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        os.makedirs(ARGS.workdir, exist_ok=True)
        cls.scenario = path("toy.yaml")
        with open(cls.scenario, "w", encoding="utf-8") as f:
            f.write("toy: scenario\n")
        cls.reference = path(f"reference-{os.getpid()}.db")
        single = plain(cls.scenario, *GRID, "--threads", "1", "--db", cls.reference)
        assert single.returncode == 0, single.stderr
        cls.rows = dump(cls.reference)
        assert len([r for r in cls.rows if r[0] == "trials"]) == 54

    def fresh(self, name):
        db = path(name)
        for suffix in ("", "-wal", "-shm"):
            if os.path.exists(db + suffix):
                os.remove(db + suffix)
        return db

    def test_three_ranks_store_the_single_process_rows(self):
        db = self.fresh("np3.db")
        run = mpirun(3, self.scenario, *GRID, "--db", db)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("54 trials run, 0 already stored, 54 of 54 in", run.stdout)
        self.assertIn("(3 MPI ranks)", run.stdout)
        self.assertEqual(run.stdout.count("trials run"), 1, run.stdout)  # rank 0 only
        self.assertEqual(dump(db), self.rows)
        again = mpirun(3, self.scenario, *GRID, "--db", db)
        self.assertEqual(again.returncode, 0, again.stderr)
        self.assertIn("0 trials run, 54 already stored, 54 of 54", again.stdout)

    def test_two_ranks_with_worker_threads_store_the_single_process_rows(self):
        db = self.fresh("np2.db")
        run = mpirun(2, self.scenario, *GRID, "--threads", "2", "--db", db)
        self.assertEqual(run.returncode, 0, run.stderr)
        self.assertIn("54 trials run, 0 already stored, 54 of 54 in", run.stdout)
        self.assertIn("(2 MPI ranks)", run.stdout)
        self.assertEqual(dump(db), self.rows)

    def test_a_shard_under_mpi_holds_the_single_process_rows_of_its_slice(self):
        db = self.fresh("np3-shard.db")
        run = mpirun(3, self.scenario, *GRID, "--shard", "2/4", "--db", db)
        self.assertEqual(run.returncode, 0, run.stderr)
        # Trial i = 3 cell + trial is in shard (i mod 4) + 1: 54 trials, shard 2 holds 14.
        self.assertIn("shard 2/4: 14 trials run, 0 already stored, 14 of 14", run.stdout)
        expected = [r for r in self.rows
                    if r[0] == "cells" or (r[1] * 3 + r[2]) % 4 == 1]
        self.assertEqual(dump(db), expected)

    def test_a_worker_aborting_the_job_leaves_a_database_the_next_run_completes(self):
        db = self.fresh("killed.db")
        # Rank 1 calls MPI_Abort when it starts its 13th trial; chunks of 4 trials were
        # committed meanwhile by rank 0.
        killed = mpirun(3, self.scenario, *GRID, "--db", db,
                        env={"TELOS_TOY_ABORT_AFTER": "12", "TELOS_TOY_DELAY_US": "3000"})
        self.assertNotEqual(killed.returncode, 0, killed.stdout)
        self.assertIn("rank 1 aborts the MPI job", killed.stderr)
        partial = dump(db)
        stored = [r for r in partial if r[0] == "trials"]
        self.assertGreater(len(stored), 0)
        self.assertLess(len(stored), 54)
        # Whatever was committed is exactly the single-process rows of those trials.
        keys = {(r[1], r[2]) for r in stored}
        self.assertEqual([r for r in partial if r[0] != "cells"],
                         [r for r in self.rows if r[0] != "cells" and (r[1], r[2]) in keys])
        resumed = mpirun(3, self.scenario, *GRID, "--db", db)
        self.assertEqual(resumed.returncode, 0, resumed.stderr)
        self.assertIn(f"{54 - len(stored)} trials run, {len(stored)} already stored, 54 of 54",
                      resumed.stdout)
        self.assertEqual(dump(db), self.rows)

    def test_a_damaged_database_is_refused_once_naming_the_row(self):
        db = self.fresh("damaged.db")
        seeded = plain(self.scenario, *GRID, "--db", db)
        self.assertEqual(seeded.returncode, 0, seeded.stderr)
        con = sqlite3.connect(db)
        con.execute("INSERT INTO trials VALUES (99, 0, 1, 'goal-reached')")
        con.commit()
        con.close()
        refused = mpirun(3, self.scenario, *GRID, "--db", db)
        self.assertNotEqual(refused.returncode, 0, refused.stdout + refused.stderr)
        self.assertEqual(refused.stderr.count("the database does not match its sweep of "), 1,
                         refused.stderr)
        self.assertIn("cell 99 trial 0 lies outside it", refused.stderr)

    def test_a_database_of_another_sweep_is_refused_once(self):
        db = self.fresh("other.db")
        seeded = plain(self.scenario, *GRID[:-6], "--trials", "3", "--seed", "12", "--db", db)
        self.assertEqual(seeded.returncode, 0, seeded.stderr)
        refused = mpirun(3, self.scenario, *GRID, "--db", db)
        self.assertNotEqual(refused.returncode, 0, refused.stdout + refused.stderr)
        self.assertEqual(refused.stderr.count("holds sweep"), 1, refused.stderr)
        self.assertIn("use another --db or remove the file", refused.stderr)
        # A cell the loader rejects on a worker stops the sweep with rank 0's one line.
        unknown = mpirun(3, self.scenario, "--grid", "foo.bar=1,2", "--progress", "none",
                         "--db", self.fresh("unknown.db"))
        self.assertNotEqual(unknown.returncode, 0, unknown.stdout + unknown.stderr)
        self.assertEqual(unknown.stderr.count("foo.bar: unknown key (sweep cell 0: foo.bar=1)"),
                         1, unknown.stderr)
        bad = mpirun(2, self.scenario, "--trials", "0")
        self.assertEqual(bad.stderr.count("--trials: expected a whole number >= 1, got 0"), 1,
                         bad.stderr)


def probe():
    """Whether mpirun starts the tool at all (a two-rank sweep of one trial)."""
    db = path(f"probe-{os.getpid()}.db")
    with open(path("probe.yaml"), "w", encoding="utf-8") as f:
        f.write("probe\n")
    run = mpirun(2, path("probe.yaml"), "--trials", "1", "--progress", "none", "--db", db)
    return run.returncode == 0, run.stderr.strip().splitlines()[:3]


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--telos", required=True)
    parser.add_argument("--mpirun", required=True)
    parser.add_argument("--workdir", required=True)
    parser.add_argument("--sanitized", default="0")
    ARGS, rest = parser.parse_known_args()
    os.makedirs(ARGS.workdir, exist_ok=True)
    ok, why = probe()
    if not ok and ARGS.sanitized == "1":
        print("skipped: mpirun does not start the sanitizer build of the tool: " + " / ".join(why))
        sys.exit(77)
    unittest.main(argv=[sys.argv[0], *rest])
