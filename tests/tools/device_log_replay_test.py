#!/usr/bin/python3
"""A recorded device session replays through the whole pipeline: `telos run --device-log` records
a simulated operator's raw signals (with a change of intent), `telos run` with
`operator.model: device-log` replays them, and the replay's trace is the original's tick for tick
— interface modes, user commands, true goals, the arm's trajectory, assistance and every
estimator's beliefs — except the `operator` column (a replay is `moving`, not `grasping`). Both
interfaces. Without the log's goal column the scenario's own intent is the truth (here the same
draw). A log the trial outlives ends with `log-ended` and no user command. A replayed log with
two presses within one tick, and a press while the button is held, records and replays its mode
switches too.

usage: device_log_replay_test.py TELOS SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

TELOS, SRC = sys.argv[1], sys.argv[2]
TIME_LIMIT = "12"


def read_csv(path):
    with open(path) as f:
        return list(csv.DictReader(f))


def run(args):
    r = subprocess.run([TELOS, "run", *args, "--quiet"], capture_output=True, text=True)
    assert r.returncode in (0, 3), r.stdout + r.stderr
    return r


class DeviceLogReplay(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        cls.dir = cls.tmp.name

    def record_and_replay(self, scenario_file, tag, strip_goal=False):
        scenario = os.path.join(SRC, "scenarios/paper", scenario_file)
        original = os.path.join(self.dir, tag + "-original")
        replay = os.path.join(self.dir, tag + "-replay")
        common = ["--seed", "4", "--set", "trial.time_limit_s=" + TIME_LIMIT,
                  "--set", "operator.intent.change_probability=1",
                  "--set", "operator.intent.nominal_duration_s=8"]
        run([scenario, "--out", original, "--device-log", *common])
        log = os.path.join(original, "device_log.csv")
        if strip_goal:
            stripped = os.path.join(self.dir, tag + "-unlabelled.csv")
            with open(log) as f, open(stripped, "w") as out:
                for line in f:
                    out.write(line.rsplit(",", 1)[0] + "\n")
            log = stripped
        run([scenario, "--out", replay, *common, "--set", "operator.model=device-log",
             "--set", "operator.log=" + log])
        return (read_csv(os.path.join(original, "trace.csv")),
                read_csv(os.path.join(replay, "trace.csv")), read_csv(log))

    def assert_same_trial(self, a, b, log):
        self.assertEqual(len(a), len(b))
        self.assertEqual(len(log), len(a), "one device-log row per tick")
        self.assertGreater(len({r["true_goal"] for r in a}), 1, "the session changes intent")
        self.assertGreater(len({r["mode"] for r in a}), 1, "the session switches modes")
        self.assertTrue(any(float(r["uh_vx"]) != 0 or float(r["uh_vz"]) != 0 for r in a))
        columns = [c for c in a[0] if c != "operator"]
        for k, (ra, rb) in enumerate(zip(a, b)):
            for c in columns:
                self.assertEqual(ra[c], rb[c], "tick %d, column %s" % (k, c))
        self.assertEqual({r["operator"] for r in b}, {"moving"})

    def test_a_joystick_session_replays_tick_for_tick(self):
        self.assert_same_trial(*self.record_and_replay("task2-joystick.yaml", "joystick"))

    def test_a_sip_n_puff_session_replays_tick_for_tick(self):
        self.assert_same_trial(*self.record_and_replay("task2-sip-n-puff.yaml", "sip-n-puff"))

    def test_without_labels_the_scenarios_intent_is_the_truth(self):
        a, b, _ = self.record_and_replay("task2-joystick.yaml", "unlabelled", strip_goal=True)
        self.assertEqual([r["true_goal"] for r in a], [r["true_goal"] for r in b])
        self.assertEqual([r["q1"] for r in a], [r["q1"] for r in b])

    def test_several_presses_within_a_tick_record_and_replay(self):
        # Two presses between ticks 50 and 51 (translation -> wrist -> finger), a press at tick 80
        # (-> translation), then, the button held, a release and a press again between ticks 80
        # and 81 (-> wrist), with the joystick pushed forward throughout.
        log = os.path.join(self.dir, "presses.csv")
        rows = [(0, 0), (0.2, 0), (0.501, 1), (0.503, 0), (0.505, 1), (0.507, 0), (0.8, 1),
                (0.803, 0), (0.806, 1), (1.5, 0), (2.5, 0)]  # beyond the 2 s trial
        with open(log, "w") as f:
            f.write("t_s,x,y,twist,mode_button,pressure\n")
            for t, button in rows:
                f.write("%s,%s,0,0,%d,0\n" % (t, 0 if t == 0 else 1, button))
        scenario = os.path.join(SRC, "scenarios/paper/task2-joystick.yaml")
        common = ["--set", "trial.time_limit_s=2", "--set", "operator.model=device-log"]
        first = os.path.join(self.dir, "presses-first")
        run([scenario, "--out", first, "--device-log", *common, "--set", "operator.log=" + log])
        recorded = os.path.join(first, "device_log.csv")
        second = os.path.join(self.dir, "presses-second")
        run([scenario, "--out", second, *common, "--set", "operator.log=" + recorded])
        a = read_csv(os.path.join(first, "trace.csv"))
        b = read_csv(os.path.join(second, "trace.csv"))
        modes = [r["mode"] for r in a]
        self.assertEqual(modes[50], "translation")
        self.assertEqual(modes[51], "finger", "two presses in one tick: two switches")
        self.assertEqual(modes[79], "finger")
        self.assertEqual(modes[80], "translation")
        self.assertEqual(modes[81], "wrist", "released and pressed again within a tick: a switch")
        self.assertEqual(len(a), len(b))
        for k, (ra, rb) in enumerate(zip(a, b)):
            self.assertEqual(ra, rb, "tick %d" % k)
        with open(os.path.join(first, "summary.json")) as f1, \
                open(os.path.join(second, "summary.json")) as f2:
            switches = [json.load(f)["metrics"]["task.mode_switches"] for f in (f1, f2)]
        self.assertEqual(switches, [4, 4])

    def test_a_log_the_trial_outlives_ends_with_log_ended(self):
        log = os.path.join(self.dir, "short.csv")
        with open(log, "w") as f:
            f.write("t_s,x,y,twist,mode_button,pressure\n0,1,0,0,0,0\n0.5,0,0,0,0,0\n")
        out = os.path.join(self.dir, "short")
        run([os.path.join(SRC, "scenarios/paper/task2-joystick.yaml"), "--out", out,
             "--set", "trial.time_limit_s=1", "--set", "operator.model=device-log",
             "--set", "operator.log=" + log])
        trace = read_csv(os.path.join(out, "trace.csv"))
        self.assertEqual(len(trace), 100)
        self.assertEqual([r["operator"] for r in trace[:52]], ["moving"] * 52)
        self.assertEqual({r["operator"] for r in trace[52:]}, {"log-ended"})
        self.assertGreater(float(trace[10]["uh_vx"]), 0.0)
        self.assertEqual({r["uh_vx"] for r in trace[52:]}, {"0"}, "no user command")

    def test_bad_logs_are_located_errors(self):
        scenario = os.path.join(SRC, "scenarios/paper/task2-joystick.yaml")
        bad = os.path.join(self.dir, "bad.csv")
        with open(bad, "w") as f:
            f.write("t_s,x,y,twist,mode_button,pressure\n0,0,0,0,0,0\n0.01,0,1.5,0,0,0\n")
        for command in (["validate", scenario], ["run", scenario, "--out",
                                                 os.path.join(self.dir, "bad")]):
            r = subprocess.run([TELOS, *command, "--set", "operator.model=device-log",
                                "--set", "operator.log=" + bad], capture_output=True, text=True)
            self.assertEqual(r.returncode, 2, r.stderr)
            self.assertIn(bad + ":3:8: y: expected a value in [-1, 1]", r.stderr)
            self.assertEqual(len(r.stderr.strip().splitlines()), 1, r.stderr)
        r = subprocess.run([TELOS, "validate", scenario, "--set", "operator.log=" + bad],
                           capture_output=True, text=True)
        self.assertEqual(r.returncode, 2)
        self.assertIn("only with model: log or model: device-log", r.stderr)


if __name__ == "__main__":
    unittest.main(argv=[sys.argv[0]])
