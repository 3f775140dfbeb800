#!/usr/bin/python3
"""SIGINT and SIGTERM to real `telos sweep` and `telos study` child processes: the trials already
running finish and are stored whole (every stored trial has its metric rows), no further trial
starts, the exit code is 128 + the signal (130, 143), and the same command then resumes to the
same database a run without a signal writes.

usage: signal_cli_test.py TELOS SOURCE_DIR
"""
import os
import signal
import sqlite3
import subprocess
import sys
import tempfile
import time
import unittest

TELOS, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
S = os.path.join(SRC, "scenarios/paper/task2-joystick.yaml")
STUDY = os.path.join(SRC, "scenarios/paper/study.yaml")


def count(db, sql):
    """The first column of `sql`'s first row, or 0 while the file or table is not there."""
    if not os.path.exists(db):
        return 0
    try:
        with sqlite3.connect("file:%s?mode=ro" % db, uri=True, timeout=5) as c:
            return c.execute(sql).fetchone()[0]
    except sqlite3.Error:
        return 0


def dump(db):
    with sqlite3.connect(db) as c:
        return (c.execute("select * from trials order by cell, trial").fetchall(),
                c.execute("select * from metrics order by cell, trial, position").fetchall())


def signal_when(argv, db, sql, at_least, sig, cwd):
    """Starts `argv`, sends `sig` once `sql` on `db` reaches `at_least`; returns the process."""
    p = subprocess.Popen(argv, stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True, cwd=cwd)
    deadline = time.monotonic() + 120
    while count(db, sql) < at_least and p.poll() is None and time.monotonic() < deadline:
        time.sleep(0.05)
    if p.poll() is None:
        p.send_signal(sig)
    out, err = p.communicate(timeout=120)
    return p.returncode, out, err


class SweepStops(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def sweep(self, db):
        return [TELOS, "sweep", S, "--trials", "40", "--db", db, "--threads", "2",
                "--progress", "none", "--set", "trial.time_limit_s=2", "--delta", "0.1,0.2"]

    def test_sigint_and_sigterm_store_whole_trials_and_resume(self):
        clean = os.path.join(self.dir, "clean.db")
        r = subprocess.run(self.sweep(clean), capture_output=True, text=True, timeout=300)
        self.assertEqual(r.returncode, 0, r.stderr)
        for sig, code in ((signal.SIGINT, 130), (signal.SIGTERM, 143)):
            with self.subTest(sig=sig):
                db = os.path.join(self.dir, "s%d.db" % sig)
                rc, _, err = signal_when(self.sweep(db), db, "select count(*) from trials", 4,
                                         sig, self.dir)
                self.assertEqual(rc, code, err)
                self.assertIn("interrupted by a signal", err)
                stored = count(db, "select count(*) from trials")
                self.assertGreaterEqual(stored, 4)
                self.assertLess(stored, 80, "the signal came too late to test anything")
                # Whole trials only: every stored trial has its metrics.
                self.assertEqual(count(db, "select count(*) from trials where not exists "
                                           "(select 1 from metrics m where m.cell = trials.cell "
                                           "and m.trial = trials.trial)"), 0)
                r = subprocess.run(self.sweep(db), capture_output=True, text=True, timeout=300)
                self.assertEqual(r.returncode, 0, r.stderr)
                self.assertIn("%d already stored" % stored, r.stdout)
                self.assertEqual(dump(db), dump(clean))


class StudyStops(unittest.TestCase):
    def test_sigint_stops_after_whole_subjects_and_resumes(self):
        with tempfile.TemporaryDirectory() as d:
            argv = [TELOS, "study", STUDY, "--subjects", "1", "--tasks", "1", "--threads", "2",
                    "--progress", "none", "--no-robustness", "--no-report", "--out", "s"]
            db = os.path.join(d, "s", "study.db")
            rc, _, err = signal_when(argv, db, "select count(*) from cross_log_loss", 1,
                                     signal.SIGINT, d)
            self.assertEqual(rc, 130, err)
            self.assertIn("interrupted by a signal", err)
            r = subprocess.run(argv, capture_output=True, text=True, timeout=600, cwd=d)
            self.assertEqual(r.returncode, 0, r.stderr)
            self.assertRegex(r.stdout, r"[1-9]\d* subjects already stored")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
