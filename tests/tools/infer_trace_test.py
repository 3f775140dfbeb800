#!/usr/bin/python3
"""`telos run` then `telos infer` on its trace.csv: infer recognises the trace, takes every
inference tick (every 10th tick at dt = 0.01 s and 10 Hz) and reproduces the run's own beliefs
of all five estimators text for text, and every estimator metric of run's summary.json. The run
has a change of intent: run's summary records it at its tick, infer's at the first inference
step that sees it. Both summaries go into tools/plot_results.py --json together.

usage: infer_trace_test.py TELOS SOURCE_DIR
"""
import csv
import json
import os
import subprocess
import sys
import tempfile
import unittest

TELOS, SRC = sys.argv[1], sys.argv[2]
SCENARIO = os.path.join(SRC, "scenarios/paper/task2-joystick.yaml")
ESTIMATORS = ["amnesic", "memory", "rbii-1", "rbii-2", "rbii-2-adaptive"]


class InferOnATrace(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.tmp = tempfile.TemporaryDirectory()
        d = cls.dir = cls.tmp.name
        subprocess.run([TELOS, "run", SCENARIO, "--seed", "7", "--out", os.path.join(d, "run"),
                        "--set", "operator.intent.change_probability=1",
                        "--set", "trial.time_limit_s=6", "--quiet"], check=True)
        r = subprocess.run([TELOS, "infer", "--goals", SCENARIO, os.path.join(d, "run/trace.csv"),
                            "--out", os.path.join(d, "beliefs.csv"),
                            "--summary", os.path.join(d, "infer.json"), "--interface", "joystick"],
                           capture_output=True, text=True)
        assert r.returncode == 0, r.stdout + r.stderr
        cls.infer_output = r.stdout
        with open(os.path.join(d, "run/trace.csv")) as f:
            cls.trace = list(csv.DictReader(f))
        with open(os.path.join(d, "beliefs.csv")) as f:
            cls.beliefs = list(csv.DictReader(f))
        with open(os.path.join(d, "run/summary.json")) as f:
            cls.run_summary = json.load(f)
        with open(os.path.join(d, "infer.json")) as f:
            cls.infer_summary = json.load(f)

    @classmethod
    def tearDownClass(cls):
        cls.tmp.cleanup()

    def test_beliefs_are_the_runs_text_for_text(self):
        ticks = self.trace[::10]
        self.assertEqual(len(ticks), 60)
        self.assertIn("60 steps (a trace's inference ticks)", self.infer_output)
        self.assertEqual(len(self.beliefs), 60 * len(ESTIMATORS))
        goals = [k[2:] for k in self.beliefs[0] if k.startswith("p_")]
        self.assertEqual(goals, ["cup_left", "cup_middle", "cup_right"])
        for i, tick in enumerate(ticks):
            for j, e in enumerate(ESTIMATORS):
                row = self.beliefs[i * len(ESTIMATORS) + j]
                self.assertEqual(row["estimator"], e)
                self.assertEqual(float(row["t"]), float(tick["t"]))
                self.assertEqual(row["map"], tick[f"{e}.map"], (tick["t"], e))
                self.assertEqual(row["confidence"], tick[f"{e}.confidence"], (tick["t"], e))
                for g in goals:
                    self.assertEqual(row[f"p_{g}"], tick[f"{e}.p.{g}"], (tick["t"], e, g))

    def test_estimator_metrics_are_the_runs(self):
        run, infer = self.run_summary["metrics"], self.infer_summary["metrics"]
        keys = [k for k in run if not k.startswith("task.")]
        self.assertEqual(keys, [k for k in infer if not k.startswith("task.")])
        for k in keys:
            self.assertEqual(run[k], infer[k], k)
        self.assertEqual(infer["task.intent_changes"], run["task.intent_changes"])
        self.assertEqual(run["task.intent_changes"], 1)

    def test_intent_change_in_both_summaries(self):
        changes = [r["t"] for a, r in zip(self.trace, self.trace[1:])
                   if a["true_goal"] != r["true_goal"]]
        self.assertEqual(len(changes), 1)
        run = self.run_summary["provenance"]["intent"]
        self.assertTrue(run["changed"])
        self.assertEqual(run["goal"], self.trace[0]["true_goal"])
        self.assertAlmostEqual(run["changes"][0]["time_s"], float(changes[0]), places=9)
        infer = self.infer_summary["provenance"]["intent"]
        self.assertEqual(infer["goal"], run["goal"])
        self.assertEqual(infer["changes"][0]["goal"], run["changes"][0]["goal"])
        # The first inference tick (a multiple of 0.1 s) at or after the change.
        first = min(float(t["t"]) for t in self.trace[::10] if float(t["t"]) >= float(changes[0]))
        self.assertAlmostEqual(infer["changes"][0]["time_s"], first, places=9)

    def test_summary_layouts_agree(self):
        self.assertEqual(list(self.infer_summary)[:5],
                         ["version", "status", "interface", "assistance", "metrics"])
        self.assertEqual(self.infer_summary["version"], self.run_summary["version"])
        self.assertEqual(self.infer_summary["interface"], self.run_summary["interface"])
        self.assertEqual(self.infer_summary["infer"]["log_format"], "trace")
        out = os.path.join(self.dir, "plots")
        r = subprocess.run(["/usr/bin/python3", os.path.join(SRC, "tools/plot_results.py"),
                            "--json", os.path.join(self.dir, "run/summary.json"),
                            os.path.join(self.dir, "infer.json"), "--out", out,
                            "--plot", "logloss"],
                           capture_output=True, text=True, env={**os.environ, "MPLBACKEND": "Agg"})
        self.assertEqual(r.returncode, 0, r.stdout + r.stderr)
        self.assertTrue(os.listdir(out))


if __name__ == "__main__":
    unittest.main(argv=sys.argv[:1])
