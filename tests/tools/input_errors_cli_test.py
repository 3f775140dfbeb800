#!/usr/bin/python3
"""One regression test per class of bad input the command line must refuse with one located
line and exit code 2 (or handle), against the real binary: priors that overflow, a reaction
delay too long, sizes beyond their bounds, huge objects, duplicate keys, unsafe names, seeds
out of range, malformed --set paths and sweep axes, logs that cannot identify beta, databases
that do not match their sweep (trial rows and metric rows), threads the system refuses, and
CLI11's own usage errors.

usage: input_errors_cli_test.py TELOS SOURCE_DIR
"""
import os
import re
import shutil
import sqlite3
import subprocess
import sys
import tempfile
import unittest

TELOS, SRC = os.path.abspath(sys.argv[1]), os.path.abspath(sys.argv[2])
S = os.path.join(SRC, "scenarios/paper/task2-joystick.yaml")
SHORT = ["--set", "trial.time_limit_s=1"]


def read(path):
    with open(path, encoding="utf-8") as f:
        return f.read()


def telos(*args, cwd=None, preexec=None):
    return subprocess.run([TELOS, *args], capture_output=True, text=True, cwd=cwd, timeout=120,
                          preexec_fn=preexec)


class Base(unittest.TestCase):
    def setUp(self):
        self.tmp = tempfile.TemporaryDirectory()
        self.dir = self.tmp.name

    def tearDown(self):
        self.tmp.cleanup()

    def write(self, name, text):
        path = os.path.join(self.dir, name)
        with open(path, "w", encoding="utf-8") as f:
            f.write(text)
        return path

    def tampered_sweep(self, name, trials, sql):
        """A finished sweep database of `trials` short trials, then `sql` run on it; returns the
        database's path and the arguments that resume the sweep."""
        db = os.path.join(self.dir, name)
        args = ["sweep", S, "--trials", str(trials), "--db", db, "--progress", "none", *SHORT]
        r = telos(*args)
        self.assertEqual(r.returncode, 0, r.stderr)
        with sqlite3.connect(db) as c:
            c.execute(sql)
        return db, args

    def assert_error(self, r, message):
        """Exit 2 and exactly one stderr line: `message` (a str: equal; a regex: matched)."""
        self.assertEqual(r.returncode, 2, r.stdout + r.stderr)
        lines = r.stderr.rstrip("\n").split("\n")
        self.assertEqual(len(lines), 1, r.stderr)
        if isinstance(message, str):
            self.assertEqual(lines[0], message)
        else:
            self.assertRegex(lines[0], message)


class Aborts(Base):
    def test_prior_weights_of_1e308_each_run(self):
        r = telos("run", S, "--out", os.path.join(self.dir, "o"), "--quiet", *SHORT,
                  "--set", "inference.prior=[1e308,1e308,1e308]")
        self.assertEqual(r.returncode, 0, r.stderr)

    def test_a_prior_weight_that_vanishes_next_to_the_largest(self):
        self.assert_error(
            telos("validate", S, "--set", "inference.prior=[1e-320,1,1e308]"),
            "telos: --set inference.prior: inference.prior[0]: expected a weight that is not "
            "negligible next to the largest (their ratio underflows to 0)")

    def test_reaction_delay_beyond_the_delay_line(self):
        for value in ["1e17", "1e16", "5"]:
            self.assert_error(
                telos("validate", S, "--set", "operator.params.reaction_delay_s=" + value),
                re.compile(r"^telos: --set operator\.params\.reaction_delay_s: expected a "
                           r"reaction delay of at most 127 ticks \(1\.27 s at dt 0\.01 s\)"))

    def test_tampered_trial_row_is_a_database_that_does_not_match(self):
        db, resume = self.tampered_sweep("s.db", 1,
                                         "insert into trials values (99, 0, 1, 'goal-reached')")
        self.assert_error(telos(*resume), "telos: %s: the database does not match its sweep of 1 cells x 1 "
                             "trials: cell 99 trial 0 lies outside it" % db)

    def test_threads_the_system_refuses(self):
        db = os.path.join(self.dir, "t.db")
        shutil.copy(S, os.path.join(self.dir, "t.yaml"))

        def limit():
            import resource
            resource.setrlimit(resource.RLIMIT_NPROC, (40, 40))

        binary = TELOS
        if os.geteuid() == 0:
            # root ignores RLIMIT_NPROC: run the child as nobody, in a folder it may write, from a
            # copy of the binary it may execute (the build folder may sit under a private one).
            os.chmod(self.dir, 0o777)
            binary = os.path.join(self.dir, "telos")
            shutil.copy(TELOS, binary)
            os.chmod(binary, 0o755)
            # and of the planner and collision modules it opens (searched beside the binary)
            for name in ("telos_ompl_planner.so", "telos_collision_fcl.so"):
                module = os.path.join(os.path.dirname(TELOS), "..", "lib", "telos", name)
                shutil.copy(module, os.path.join(self.dir, name))
                os.chmod(os.path.join(self.dir, name), 0o755)

            def limit():  # noqa: F811
                import resource
                os.setgid(65534)
                os.setuid(65534)
                resource.setrlimit(resource.RLIMIT_NPROC, (40, 40))
        r = subprocess.run([binary, "sweep", os.path.join(self.dir, "t.yaml"), "--trials", "1",
                            "--db", db, "--threads", "500", "--progress", "none", *SHORT],
                           capture_output=True, text=True, cwd=self.dir, timeout=120,
                           env=dict(os.environ, TELOS_PLAN_CACHE="off"), preexec_fn=limit)
        self.assert_error(r, re.compile(r"^telos: --threads: could not start 500 threads \(the "
                                        r"system refused thread \d+: .*\); ask for fewer$"))


class ValidatedThenFailing(Base):
    def test_size_driving_values_have_bounds(self):
        cases = {
            "trial.time_limit_s=1e8": "telos: --set trial.time_limit_s: expected at most "
                                      "1000000 ticks per trial (time_limit_s / dt), got "
                                      "10000000000",
            "trial.dt=1e-300": re.compile(r"^telos: --set trial\.dt: expected at most 1000000 "
                                          r"ticks per trial"),
            "inference.rate_hz=1e9": "telos: --set inference.rate_hz: expected an inference "
                                     "rate of at most 1000 Hz, got 1e+09",
            "inference.rate_hz=150": "telos: --set inference.rate_hz: expected at most one "
                                     "inference step per tick, 1 / dt = 100 Hz, got 150",
            "inference.window_s=1e18": re.compile(r"^telos: --set inference\.window_s: expected "
                                                  r"at most 10000 samples in the moving-average"),
            "planner.max_iterations=1000000000000": re.compile(
                r"^telos: --set planner\.max_iterations: expected a number of iterations in "),
        }
        for override, message in cases.items():
            with self.subTest(override):
                self.assert_error(telos("validate", S, "--set", override), message)

    def test_objects_beyond_ten_metres_are_refused(self):
        self.assert_error(telos("validate", S, "--set", "world.objects[0].radius=1e11"),
                          "telos: --set world.objects[0].radius: expected a radius of at most "
                          "10 m")
        self.assert_error(telos("validate", S, "--set", "world.objects[0].position=[1e200,0,0]"),
                          "telos: --set world.objects[0].position: expected coordinates of at "
                          "most 10 m")

    def test_sweep_size_is_bounded(self):
        self.assert_error(telos("sweep", S, "--delta", "0:0.5:1000000000", "--db",
                                os.path.join(self.dir, "x.db")),
                          re.compile(r"^telos: --delta: inference\.delta: expected n <= 100000"))
        self.assert_error(telos("sweep", S, "--trials", "100000000", "--db",
                                os.path.join(self.dir, "x.db")),
                          "telos: --trials: expected at most 10000000 trials per sweep, got 1 "
                          "cells x 100000000 trials")
        self.assert_error(telos("sweep", S, "--grid", "inference.beta=" + ",".join(["1"] * 400),
                                "--grid", "inference.kappa=" + ",".join(["1"] * 400), "--db",
                                os.path.join(self.dir, "x.db")),
                          "telos: --delta, --beta, --grid: expected at most 100000 grid cells "
                          "(the product of the axes' sizes), got 160000")
        self.assertFalse(os.path.exists(os.path.join(self.dir, "x.db")))


class SilentWrongOutput(Base):
    def test_duplicate_key_is_an_error_at_the_second(self):
        text = read(S).replace("  dt: 0.01\n", "  dt: 0.01\n  dt: 5\n")
        path = self.write("dup.yaml", text)
        self.assert_error(telos("validate", path),
                          "telos: %s:7:3: trial.dt: duplicate key; it is first given at line 6"
                          % path)

    def test_names_are_one_safe_path_component(self):
        text = read(S)
        for bad in ["../../escaped", "/tmp/abs", "cup,left", ".hidden"]:
            with self.subTest(bad):
                path = self.write("n.yaml", text.replace("name: task2-joystick",
                                                         'name: "%s"' % bad))
                r = telos("validate", path)
                self.assert_error(r, re.compile(r"^telos: %s:3:7: name: expected a name of 1 to "
                                                r"64 characters" % re.escape(path)))
        self.assert_error(telos("validate", S, "--set", "goals[0].name=cup,left"),
                          re.compile(r"^telos: --set goals\[0\]\.name: expected a name"))
        self.assert_error(telos("validate", S, "--set", "world.objects[1].name=cup_left"),
                          "telos: --set world.objects[1].name: duplicate object name 'cup_left' "
                          "(also world.objects[0])")
        nul = self.write("nul.yaml", text.replace("name: task2-joystick", 'name: "task2\\0x"'))
        self.assert_error(telos("run", nul, "--quiet"),
                          re.compile(r"^telos: .*nul\.yaml:3:7: name: .*got 'task2\\x00x'$"))

    def test_seeds_out_of_range_are_refused(self):
        for seed in ["-1", "18446744073709551616", "abc", "1e3", "+1"]:
            for cmd in (["run", S], ["sweep", S], ["fit-beta", "--goals", S, S],
                        ["study", os.path.join(SRC, "scenarios/paper/study.yaml")],
                        ["fit", "--goals", S, S], ["hil", S]):
                with self.subTest(seed=seed, cmd=cmd[0]):
                    r = telos(*cmd, "--seed", seed, cwd=self.dir)
                    self.assert_error(r, re.compile(
                        r"^telos: --seed: expected a seed: an integer in "
                        r"\[0, 18446744073709551615\], got '%s'" % re.escape(seed)))
        r = telos("run", S, "--seed", "18446744073709551615", "--out",
                  os.path.join(self.dir, "o"), "--quiet", *SHORT)
        self.assertIn(r.returncode, (0, 3), r.stderr)

    def test_sweep_axes_and_set_paths(self):
        self.assert_error(telos("sweep", S, "--delta", "", "--db", os.path.join(self.dir, "d")),
                          "telos: --delta: inference.delta: expected a:b:n or a comma list "
                          "v1,v2,…, got ''")
        self.assert_error(telos("validate", S, "--set", "goals[1x].name=a"),
                          "telos: --set goals[1x].name: not a key path: '[1x]' is not a list "
                          "index (expected [0], [1], ...)")
        self.assert_error(telos("validate", S, "--set", "inference..delta=0.2"),
                          "telos: --set inference..delta: not a key path: an empty key")
        self.assert_error(telos("validate", S, "--set", "goals[-1].name=a"),
                          "telos: --set goals[-1].name: not a key path: '[-1]' is not a list "
                          "index (expected [0], [1], ...)")

    def test_logs_without_action_information_cannot_identify_beta(self):
        rows = ["t,x,y,z,vx,vy,vz,goal"] + ["%.1f,0.3,-0.2,0.3,0,0,0,cup_left" % (0.1 * i)
                                            for i in range(20)]
        idle = self.write("idle.csv", "\n".join(rows) + "\n")
        one = self.write("one.csv", "t,x,y,z,vx,vy,vz,goal\n0,0.3,-0.2,0.3,0.1,0,0,cup_left\n")
        for log, cmd in ((idle, ["fit-beta"]), (one, ["fit-beta"]),
                         (idle, ["fit", "--params", "beta,kappa", "--folds", "2", one])):
            with self.subTest(log=log, cmd=cmd):
                where = one + " (and 1 more logs)" if cmd[0] == "fit" else log
                self.assert_error(telos(*cmd, "--goals", S, log),
                                  re.compile(r"^telos: %s: the logs cannot identify beta: [01] of "
                                             r"\d+ steps carry an action sample that tells the "
                                             r"goals apart" % re.escape(where)))

    def test_merge_and_resume_check_metric_rows(self):
        db, resume = self.tampered_sweep("m.db", 2, "delete from metrics where trial = 1")
        message = ("telos: %s: the database does not match its sweep of 1 cells x 2 trials: cell "
                   "0 trial 1 is stored without its metric rows")
        self.assert_error(telos("merge", os.path.join(self.dir, "all.db"), db),
                          message % db)
        self.assertFalse(os.path.exists(os.path.join(self.dir, "all.db")))
        self.assert_error(telos(*resume), message % db)


class Messages(Base):
    def test_usage_errors_are_one_line_and_exit_2(self):
        cases = [
            (["run", S, "--seed", "abc"], r"--seed"),
            (["run"], r"scenario is required"),
            (["run", S, "--frob"], r"--frob"),
            (["run", S, "--out", "a", "--out", "b"], r"--out"),
            (["validate"], r"files is required"),
        ]
        for argv, needle in cases:
            with self.subTest(argv):
                r = telos(*argv, cwd=self.dir)
                self.assert_error(r, re.compile(r"^telos: .*%s.*\(see telos %s --help\)$"
                                                % (needle, argv[0])))
        self.assert_error(telos("frobnicate"),
                          re.compile(r"^telos: unknown command 'frobnicate'; expected one of: "
                                     r".*\brun\b"))
        self.assert_error(telos(), re.compile(r"^telos: a command is required; expected one of"))
        self.assertEqual(telos("--help").returncode, 0)
        self.assertEqual(telos("run", "--help").returncode, 0)

    def test_an_unknown_operator_parameter_names_its_key_path(self):
        self.assert_error(telos("validate", S, "--set", "operator.params.nonexistent=1"),
                          re.compile(r"^telos: --set operator\.params\.nonexistent: unknown "
                                     r"operator parameter"))

    def test_a_duplicate_goal_name_names_its_key_path(self):
        self.assert_error(telos("validate", S, "--set", "goals[1].name=cup_left"),
                          "telos: --set goals[1].name: duplicate goal name 'cup_left' (also "
                          "goals[0])")


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1], verbosity=2)
