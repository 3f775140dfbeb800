#!/usr/bin/python3
"""Renders every plot of tools/plot_results.py from small fixtures: a toy sweep database made by
sweep_toy_tool and a few summary.json files; checks each is a PNG of nonzero size."""

import argparse
import contextlib
import importlib.util
import io
import json
import os
import shutil
import subprocess
import sys
import types
import unittest

ARGS = None
PLOT = None
PNG_SIGNATURE = b"\x89PNG\r\n\x1a\n"


def run_script(*argv):
    """Runs the script's main in this process (one matplotlib import for every case)."""
    out, err = io.StringIO(), io.StringIO()
    with contextlib.redirect_stdout(out), contextlib.redirect_stderr(err):
        code = PLOT.main(list(argv))
    return types.SimpleNamespace(returncode=code, stdout=out.getvalue(), stderr=err.getvalue())


def write_summaries(folder, interfaces=("joystick", "sip-n-puff"),
                    modes=("none", "rbii-1", "rbii-2")):
    """12 summaries: 2 interfaces x 3 assistance modes x 2 seeds, with the simulation's names."""
    os.makedirs(folder, exist_ok=True)
    n = 0
    for interface in interfaces:
        for assistance in modes:
            for seed in (1, 2):
                metrics = {"task.time_s": 30.0 + seed + (10 if assistance == "none" else 0),
                           "task.mode_switches": 8 + seed, "task.collisions": 0,
                           "task.completed": 1}
                for k, e in enumerate(("amnesic", "memory", "rbii-1", "rbii-2")):
                    cc = 20.0 + 15 * k + seed
                    metrics[f"{e}.correct_confident_pct"] = cc
                    metrics[f"{e}.incorrect_confident_pct"] = 10.0
                    metrics[f"{e}.uncertain_pct"] = 90.0 - cc
                    if e != "amnesic":
                        metrics[f"{e}.log_loss"] = 1.5 - 0.2 * k + 0.01 * seed
                    for p in range(10, 101, 10):
                        metrics[f"{e}.correct_confident_pct_at_{p}"] = cc * p / 100
                        if e != "amnesic":
                            metrics[f"{e}.log_loss_at_{p}"] = (1.5 - 0.2 * k) * (2 - p / 100)
                doc = {"seed": seed, "scenario_hash": "fixture", "version": "0.1.0",
                       "assistance": assistance, "interface": interface, "metrics": metrics}
                run_dir = os.path.join(folder, f"run{n}")
                os.makedirs(run_dir, exist_ok=True)
                with open(os.path.join(run_dir, "summary.json"), "w", encoding="utf-8") as f:
                    json.dump(doc, f)
                n += 1


class PlotResults(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        shutil.rmtree(ARGS.workdir, ignore_errors=True)
        os.makedirs(ARGS.workdir)
        cls.db = os.path.join(ARGS.workdir, "toy.db")
        subprocess.run([ARGS.toy_tool, "--db", cls.db, "--trials", "3", "--paper"], check=True,
                       capture_output=True)
        cls.json_dir = os.path.join(ARGS.workdir, "runs")
        write_summaries(cls.json_dir)

    def assert_png(self, path):
        self.assertTrue(os.path.isfile(path), path)
        self.assertGreater(os.path.getsize(path), 1000, path)
        with open(path, "rb") as f:
            self.assertEqual(f.read(8), PNG_SIGNATURE, path)

    def test_every_plot_from_json(self):
        out = os.path.join(ARGS.workdir, "from_json")
        result = run_script("--json", self.json_dir, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("progress_correct_confident.png", "progress_log_loss.png",
                     "log_loss_bars.png", "task_bars.png"):
            self.assert_png(os.path.join(out, name))
        # No sweep axes in JSON: the heatmaps are skipped, with a reason.
        self.assertIn("skipping heatmap", result.stderr)
        self.assertFalse(os.path.exists(os.path.join(out, "heatmap_log_loss.png")))

    def test_every_plot_from_a_sweep_database(self):
        out = os.path.join(ARGS.workdir, "from_db")
        result = run_script("--db", self.db, "--out", out)
        self.assertEqual(result.returncode, 0, result.stderr)
        for name in ("progress_correct_confident.png", "progress_log_loss.png",
                     "log_loss_bars.png", "task_bars.png", "heatmap_log_loss.png",
                     "heatmap_correct_confident.png"):
            self.assert_png(os.path.join(out, name))

    def test_where_filters_cells(self):
        out = os.path.join(ARGS.workdir, "where")
        result = run_script("--db", self.db, "--out", out, "--plot", "heatmap",
                            "--where", "assistance.estimator=rbii-2")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_png(os.path.join(out, "heatmap_log_loss.png"))
        bad = run_script("--db", self.db, "--out", out, "--where", "nokey=1")
        self.assertEqual(bad.returncode, 2)
        self.assertIn("--where nokey=1: expected key=value with a swept key", bad.stderr)

    def test_the_script_runs_as_a_program(self):
        result = subprocess.run(["/usr/bin/python3", ARGS.script, "--db", self.db, "--out",
                                 os.path.join(ARGS.workdir, "program"), "--plot", "logloss"],
                                capture_output=True, text=True, check=False)
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assert_png(os.path.join(ARGS.workdir, "program", "log_loss_bars.png"))

    def test_formats_and_dpi_read_back_from_the_files(self):
        from PIL import Image
        out = os.path.join(ARGS.workdir, "formats")
        self.assertEqual(run_script("--json", self.json_dir, "--out", out, "--plot",
                                    "logloss").returncode, 0)
        with Image.open(os.path.join(out, "log_loss_bars.png")) as im:  # default: 200 dpi PNG
            self.assertAlmostEqual(im.info["dpi"][0], 200, places=2)
            self.assertEqual(im.size, (1300, 880))  # 6.5 x 4.4 inches
        self.assertEqual(run_script("--json", self.json_dir, "--out", out, "--plot", "logloss",
                                    "--dpi", "300").returncode, 0)
        with Image.open(os.path.join(out, "log_loss_bars.png")) as im:
            self.assertAlmostEqual(im.info["dpi"][0], 300, places=2)
            self.assertEqual(im.size, (1950, 1320))
        for fmt, magic in (("pdf", b"%PDF"), ("svg", b"<?xml")):
            self.assertEqual(run_script("--json", self.json_dir, "--out", out, "--plot",
                                        "logloss", "--format", fmt).returncode, 0)
            with open(os.path.join(out, f"log_loss_bars.{fmt}"), "rb") as f:
                self.assertEqual(f.read(len(magic)), magic)
        with contextlib.redirect_stderr(io.StringIO()), self.assertRaises(SystemExit) as e:
            PLOT.main(["--json", self.json_dir, "--out", out, "--format", "gif"])
        self.assertEqual(e.exception.code, 2)

    def svg_text(self, *argv):
        out = os.path.join(ARGS.workdir, "svg")
        shutil.rmtree(out, ignore_errors=True)
        result = run_script(*argv, "--out", out, "--format", "svg")
        self.assertEqual(result.returncode, 0, result.stderr)
        texts = {}
        for name in os.listdir(out):
            with open(os.path.join(out, name), encoding="utf-8") as f:
                texts[name] = f.read()
        return texts

    def test_panels_name_the_interface_and_captions_state_n(self):
        folder = os.path.join(ARGS.workdir, "joystick_only")
        write_summaries(folder, interfaces=("joystick",))
        svg = self.svg_text("--json", folder, "--plot", "progress")
        text = svg["progress_correct_confident.svg"]
        self.assertIn("3-axis joystick (n = 2 trials)", text)  # 2 teleoperated trials
        self.assertNotIn(">all", text)
        self.assertIn("mean ± s.e. over n trials", text)

    def test_the_task_plot_is_drawn_for_teleoperation_alone(self):
        folder = os.path.join(ARGS.workdir, "teleop_only")
        write_summaries(folder, modes=("none",))
        svg = self.svg_text("--json", folder, "--plot", "task")
        self.assertIn("Teleop", svg["task_bars.svg"])
        self.assertIn("n = 2 trials", svg["task_bars.svg"])

    def test_a_database_names_its_scenario_for_unswept_axes(self):
        scenario = os.path.join(ARGS.workdir, "scenario.yaml")
        with open(scenario, "w", encoding="utf-8") as f:
            f.write("interface: {type: sip-n-puff}\nassistance: {estimator: none}\n")
        svg = self.svg_text("--db", self.db, "--plot", "progress", "--scenario", scenario,
                            "--where", "assistance.estimator=none")
        self.assertIn("Sip-N-Puff", svg["progress_log_loss.svg"])

    def test_without_its_scenario_a_database_says_the_interface_is_not_recorded(self):
        out = os.path.join(ARGS.workdir, "no_scenario")
        result = run_script("--db", self.db, "--plot", "progress", "--where",
                            "assistance.estimator=none", "--out", out, "--format", "svg")
        self.assertEqual(result.returncode, 0, result.stderr)
        self.assertIn("--scenario FILE names them", result.stderr)
        with open(os.path.join(out, "progress_log_loss.svg"), encoding="utf-8") as f:
            text = f.read()
        self.assertIn("interface not recorded (n = ", text)
        self.assertNotIn(">all", text)

    def test_heatmap_labels_are_dark_on_light_cells(self):
        svg = self.svg_text("--db", self.db, "--plot", "heatmap")
        text = svg["heatmap_correct_confident.svg"]
        # The cells' values are the 8-point labels: default (black) text on the light cells,
        # white on the dark ones; both occur on this grid.
        dark = text.count('<text style="font: 8px')
        light = text.count('<text style="fill: #ffffff; font: 8px')
        self.assertGreater(dark, 0, "no dark label")
        self.assertGreater(light, 0, "no white label")
        self.assertEqual(dark + light, 9)

    def test_every_title_and_label_fits_in_its_figure(self):
        # One panel (joystick only) is the narrowest figure; every text the figure draws must
        # lie inside it, since savefig clips what is outside.
        folder = os.path.join(ARGS.workdir, "one_panel")
        write_summaries(folder, interfaces=("joystick",))
        outside = []
        original = PLOT.style.save_figure

        def check_then_save(plt, fig, out_dir, stem, fmt, dpi):
            fig.canvas.draw()
            renderer = fig.canvas.get_renderer()
            texts = list(fig.texts)
            for ax in fig.axes:
                texts += [ax.title, ax.xaxis.label, ax.yaxis.label, *ax.get_xticklabels()]
            for t in texts:
                if t.get_visible() and t.get_text():
                    box = t.get_window_extent(renderer)
                    if (box.x0 < -0.5 or box.y0 < -0.5 or box.x1 > fig.bbox.x1 + 0.5 or
                            box.y1 > fig.bbox.y1 + 0.5):
                        outside.append(f"{stem}: {t.get_text()!r}")
            return original(plt, fig, out_dir, stem, fmt, dpi)

        PLOT.style.save_figure = check_then_save
        try:
            for argv in (("--json", folder), ("--json", self.json_dir), ("--db", self.db)):
                out = os.path.join(ARGS.workdir, "fits")
                result = run_script(*argv, "--out", out)
                self.assertEqual(result.returncode, 0, result.stderr)
        finally:
            PLOT.style.save_figure = original
        self.assertEqual(outside, [])

    def test_progress_error_bars_are_dodged(self):
        # The estimators' points at one progress step stand side by side, never on one x.
        import matplotlib.pyplot as plt
        xs = {}
        original = PLOT.style.save_figure

        def record(plt_, fig, out_dir, stem, fmt, dpi):
            for bars in fig.axes[0].containers:  # one ErrorbarContainer per estimator
                xs.setdefault(stem, {})[bars.get_label()] = list(bars.lines[0].get_xdata())
            return original(plt_, fig, out_dir, stem, fmt, dpi)

        PLOT.style.save_figure = record
        try:
            result = run_script("--json", self.json_dir, "--out",
                                os.path.join(ARGS.workdir, "dodged"), "--plot", "progress")
        finally:
            PLOT.style.save_figure = original
            plt.close("all")
        self.assertEqual(result.returncode, 0, result.stderr)
        curves = xs["progress_correct_confident"]
        self.assertEqual(sorted(curves), ["Amnesic", "Memory", "RBII-1", "RBII-2"])
        for step in range(10):
            at_step = [curves[e][step] for e in curves]
            self.assertEqual(len(set(at_step)), 4, at_step)
            self.assertLess(max(at_step) - min(at_step), 10)  # within one progress step
            self.assertAlmostEqual(sum(at_step) / 4, 10 * (step + 1))  # centred on it

    def test_one_standard_error_helper(self):
        m, se = PLOT.mean_se([4.0])
        self.assertEqual(m, 4.0)
        self.assertTrue(se != se)  # n = 1: not defined (nan), as in the study report

    def test_bad_input_is_one_line_and_nonzero(self):
        out = os.path.join(ARGS.workdir, "bad")
        missing = run_script("--db", os.path.join(ARGS.workdir, "missing.db"), "--out", out)
        self.assertEqual(missing.returncode, 2)
        self.assertEqual(missing.stderr.count("\n"), 1)
        self.assertIn("missing.db: no such sweep database", missing.stderr)
        heatmap = run_script("--json", self.json_dir, "--out", out, "--plot", "heatmap")
        self.assertEqual(heatmap.returncode, 2)
        self.assertIn("heatmaps need a sweep database", heatmap.stderr)


if __name__ == "__main__":
    parser = argparse.ArgumentParser()
    parser.add_argument("--script", required=True)
    parser.add_argument("--toy-tool", required=True)
    parser.add_argument("--workdir", required=True)
    ARGS, rest = parser.parse_known_args()
    spec = importlib.util.spec_from_file_location("plot_results", ARGS.script)
    PLOT = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(PLOT)
    unittest.main(argv=[sys.argv[0], *rest])
