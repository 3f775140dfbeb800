#!/usr/bin/python3
"""`telos sweep` from the command line: one-line errors with a non-zero exit for bad arguments,
the summary of a database, and (with the toy scenario loader) a full sweep, its resume, thread
independence and the refusal of a database of another sweep."""

import argparse
import os
import shutil
import sqlite3
import subprocess
import sys
import unittest

ARGS = None


def telos(*argv):
    return subprocess.run([ARGS.telos, "sweep", *argv], capture_output=True, text=True,
                          check=False, cwd=ARGS.workdir)


def merge(*argv):
    return subprocess.run([ARGS.telos, "merge", *argv], capture_output=True, text=True,
                          check=False, cwd=ARGS.workdir)


def dump(db):
    con = sqlite3.connect(db)
    rows = []
    for table, order in (("cells", "cell, axis"), ("trials", "cell, trial"),
                         ("metrics", "cell, trial, position")):
        rows += [(table, *r) for r in con.execute(f"SELECT * FROM {table} ORDER BY {order}")]
    con.close()
    return rows


class SweepCli(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(ARGS.workdir, ignore_errors=True)
        os.makedirs(ARGS.workdir)
        cls.db = os.path.join(ARGS.workdir, "toy.db")
        subprocess.run([ARGS.toy_tool, "--db", cls.db, "--trials", "3", "--paper"], check=True,
                       capture_output=True)
        cls.scenario = os.path.join(ARGS.workdir, "toy.yaml")
        with open(cls.scenario, "w", encoding="utf-8") as f:
            f.write("toy: scenario\n")

    def assert_one_line_error(self, result, text):
        self.assertNotEqual(result.returncode, 0)
        self.assertEqual(result.stderr.count("\n"), 1, result.stderr)
        self.assertIn(text, result.stderr)

    def test_bad_grids_are_refused_before_loading(self):
        self.assert_one_line_error(telos("missing.yaml", "--grid", "k=0:1"),
                                   "--grid: k: expected a range a:b:n (three fields), got '0:1'")
        self.assert_one_line_error(telos("missing.yaml", "--delta", "0:0.5:0"),
                                   "--delta: inference.delta: expected a whole number n >= 1")
        self.assert_one_line_error(telos("missing.yaml", "--beta", "x,,y"),
                                   "--beta: inference.beta: expected a:b:n or a comma list")
        self.assert_one_line_error(telos("missing.yaml", "--grid", "nokey"),
                                   "--grid: expected key.path=a:b:n")
        self.assert_one_line_error(
            telos("missing.yaml", "--delta", "0,1", "--grid", "inference.delta=0:1:3"),
            "--grid: inference.delta: this key is already swept")
        self.assert_one_line_error(telos("missing.yaml", "--trials", "0"),
                                   "--trials: expected a whole number >= 1, got 0")
        self.assert_one_line_error(telos(), "expected a SCENARIO file (or --summary FILE.db)")

    def test_summary_table_and_csv(self):
        result = telos("--summary", self.db)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("cell  inference.delta  inference.beta  assistance.estimator  metric", result.stdout)
        self.assertNotIn("rbii-2.log_loss_at_100", result.stdout)  # the compact default
        self.assertIn("27 cells x 3 trials", result.stdout)
        every = telos("--summary", self.db, "--metrics", "all")
        self.assertEqual(every.returncode, 0, every.stderr)
        self.assertIn("rbii-2.log_loss_at_100", every.stdout)
        csv = telos("--summary", self.db, "--summary-csv", "-")
        self.assertEqual(csv.returncode, 0, csv.stderr)
        lines = csv.stdout.splitlines()
        self.assertEqual(lines[0], "cell,inference.delta,inference.beta,assistance.estimator,"
                                   "metric,n,mean,sd,ci95_low,ci95_high")
        self.assertTrue(lines[1].startswith("0,0,0,none,amnesic.correct_confident_pct,3,"))
        self.assert_one_line_error(telos("--summary", "missing.db"),
                                   "missing.db: no such sweep database")

    def test_full_sweep_resume_threads_and_refusal(self):
        if ARGS.toy != "1":
            self.skipTest("needs the toy scenario loader")
        a = os.path.join(ARGS.workdir, "a.db")
        b = os.path.join(ARGS.workdir, "b.db")
        grid = ["--delta", "0:0.5:3", "--beta", "0:10:2", "--trials", "3", "--seed", "9"]
        first = telos(self.scenario, *grid, "--threads", "2", "--db", a, "--progress", "lines")
        self.assertEqual(first.returncode, 0, first.stderr)
        self.assertIn("18 trials run, 0 already stored, 18 of 18", first.stdout)
        self.assertEqual(first.stderr.count(" done (inference.delta="), 6)
        again = telos(self.scenario, *grid, "--threads", "2", "--db", a)
        self.assertIn("0 trials run, 18 already stored", again.stdout)
        one = telos(self.scenario, *grid, "--threads", "1", "--db", b, "--progress", "none")
        self.assertEqual(one.returncode, 0, one.stderr)
        self.assertEqual(one.stderr, "")
        self.assertEqual(dump(a), dump(b))
        other = telos(self.scenario, "--delta", "0:0.5:3", "--beta", "0:10:2", "--trials", "3",
                      "--seed", "10", "--db", a)
        self.assert_one_line_error(other, "holds sweep")
        self.assertIn("use another --db or remove the file", other.stderr)
        # Repeated --grid / --set take one value each, so the scenario may come last.
        later = telos("--grid", "inference.delta=0,0.5", "--grid", "inference.beta=1", "--set",
                      "inference.kappa=2", self.scenario, "--trials", "1", "--db",
                      os.path.join(ARGS.workdir, "d.db"))
        self.assertEqual(later.returncode, 0, later.stderr)
        self.assertIn("2 trials run", later.stdout)
        unknown = telos(self.scenario, "--grid", "foo.bar=1,2", "--db",
                        os.path.join(ARGS.workdir, "c.db"))
        self.assert_one_line_error(unknown, "foo.bar: unknown key (sweep cell 0: foo.bar=1)")

    def test_shards_merge_to_the_single_process_tables(self):
        if ARGS.toy != "1":
            self.skipTest("needs the toy scenario loader")
        w = ARGS.workdir
        grid = ["--delta", "0:0.5:3", "--beta", "0:10:2", "--trials", "4", "--seed", "5",
                "--progress", "none"]
        whole = telos(self.scenario, *grid, "--threads", "1", "--db", os.path.join(w, "w.db"))
        self.assertEqual(whole.returncode, 0, whole.stderr)
        shards = [os.path.join(w, f"s{k}.db") for k in (1, 2, 3)]
        for k, db in enumerate(shards, start=1):
            run = telos(self.scenario, *grid, "--shard", f"{k}/3", "--db", db)
            self.assertEqual(run.returncode, 0, run.stderr)
            # 24 trials: indices i = 4 cell + trial, shard (i mod 3) + 1 holds 8 of them.
            self.assertIn(f"shard {k}/3: 8 trials run, 0 already stored, 8 of 8 in", run.stdout)
        again = telos(self.scenario, *grid, "--shard", "2/3", "--db", shards[1])
        self.assertIn("shard 2/3: 0 trials run, 8 already stored", again.stdout)
        out = os.path.join(w, "merged.db")
        missing = merge(out, shards[0], shards[2])
        self.assert_one_line_error(missing, "8 of 24 trials of sweep")
        self.assertIn("are in no input (cell 0 trial 1, cell 1 trial 0,", missing.stderr)
        self.assertFalse(os.path.exists(out))
        twice = merge(out, *shards, shards[0])
        self.assert_one_line_error(twice, "8 trials are in more than one input (cell 0 trial 0 in")
        done = merge(out, *shards)
        self.assertEqual(done.returncode, 0, done.stderr)
        self.assertIn("24 trials merged from 3 inputs, 0 already in", done.stdout)
        self.assertEqual(dump(out), dump(os.path.join(w, "w.db")))
        partial = merge(os.path.join(w, "partial.db"), shards[1], "--allow-incomplete")
        self.assertEqual(partial.returncode, 0, partial.stderr)
        self.assertIn("incomplete: 16 of 24 trials are in no input (cell 0 trial 0,", partial.stderr)
        other_grid = [("6" if a == "5" else a) for a in grid]  # another sweep seed
        other = telos(self.scenario, *other_grid, "--shard", "1/3", "--db",
                      os.path.join(w, "other.db"))
        self.assertEqual(other.returncode, 0, other.stderr)
        refused = merge(os.path.join(w, "x.db"), shards[0], os.path.join(w, "other.db"))
        self.assert_one_line_error(refused, "shards of different sweeps cannot be merged")
        self.assertIn("other.db: holds sweep", refused.stderr)
        self.assert_one_line_error(telos(self.scenario, "--shard", "4/3"),
                                   "--shard: expected K/N with whole numbers 1 <= K <= N, got '4/3'")


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--telos", required=True)
    parser.add_argument("--toy", required=True)
    parser.add_argument("--toy-tool", required=True)
    parser.add_argument("--workdir", required=True)
    ARGS, rest = parser.parse_known_args()
    unittest.main(argv=[sys.argv[0], *rest])
