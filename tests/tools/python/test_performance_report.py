"""Unit tests of tools/performance_report.py's reading of benchmark output: families of
BM_…/goals:N and the bank-step table, the preset from a CMakeCache.txt, the sweep-cost
prediction worked by hand, a benchmark target that is not built (named as missing, not an
error), and the hand-measured section carried over from the file being replaced.
Run: /usr/bin/python3 -m unittest discover -s tests/tools/python (ctest: python.study_report)."""
import os
import sys
import tempfile
import unittest

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools")
sys.path.insert(0, os.path.abspath(TOOLS))

import performance_report as pr  # noqa: E402


def bench(name, cpu, unit="us"):
    return {"name": name, "real_time": cpu, "cpu_time": cpu, "time_unit": unit}


class Families(unittest.TestCase):
    def test_groups_by_family_sorted_by_n_and_ignores_others(self):
        benches = [bench("BM_Tick/goals:64", 9.0), bench("BM_Tick/goals:4", 3.0),
                   bench("BM_Tick/obstacles:8", 4.0), bench("BM_Trial30s", 30.0, "ms"),
                   bench("BM_TrialGoals/goals:1000/iterations:3", 5.0, "ms")]
        fams = pr.families(benches, "goals")
        self.assertEqual(sorted(fams), ["BM_Tick", "BM_TrialGoals"])
        self.assertEqual([n for n, _ in fams["BM_Tick"]], [4, 64])
        self.assertEqual([n for n, _ in fams["BM_TrialGoals"]], [1000])
        self.assertEqual(pr.families(None, "goals"), {})

    def test_seconds_follows_the_time_unit(self):
        self.assertAlmostEqual(pr.seconds(bench("x", 2.5, "ms")), 2.5e-3)
        self.assertAlmostEqual(pr.seconds(bench("x", 7.0, "ns"), "cpu_time"), 7e-9)


class Inference(unittest.TestCase):
    def test_bank_families_by_goals_in_one_table(self):
        # Names as inference_bench writes them (ArgName "goals"); 2.5 µs and 60 µs CPU.
        benches = [bench("BM_BankStep/goals:1024", 60.0), bench("BM_BankStep/goals:4", 2.5),
                   bench("BM_BankStepPaperFour/goals:4", 0.5, "us"),
                   bench("BM_TranscendentalFloor/goals:1024", 33000.0, "ns"),
                   bench("BM_Rbii2Step/4", 100.0, "ns"), bench("BM_Rbii2HandLoop/4", 62.5, "ns")]
        with tempfile.TemporaryDirectory() as d:
            text = "\n".join(pr.inference_section(benches, d, {"fmt": "png", "dpi": 50}))
            self.assertTrue(os.path.exists(os.path.join(d, "performance-bank-goals.png")))
        self.assertIn("| 4 | 2.5 | 0.5 | n/a |", text)
        self.assertIn("| 1024 | 60 | n/a | 33 |", text)
        self.assertIn("| 4 | 0.1 | 0.0625 | 1.60 |", text)  # 100 / 62.5 = 1.6

    def test_without_the_bank_family_named_missing(self):
        text = "\n".join(pr.inference_section([bench("BM_Other/goals:4", 1.0)], ".", {}))
        self.assertIn("inference_bench is missing", text)


class Study(unittest.TestCase):
    def test_cpu_rate_on_idle_cores(self):
        # 1,680 trials in 29.5 s CPU: 56.9 trials per CPU second, 113.8 on two idle cores.
        b = {"name": "BM_StudyFull/2/0/iterations:1/manual_time", "real_time": 116.0,
             "cpu_time": 0.5, "time_unit": "s", "trials": 1680.0, "trials_per_s": 14.4,
             "cpu_s": 29.5, "trials_per_cpu_s": 1680.0 / 29.5}
        text = "\n".join(pr.study_section([b], False))
        self.assertIn("1,680 trials in 116 s, **14.4 trials/s** (wall)", text)
        self.assertIn("29.5 s CPU, 56.9 trials per CPU second, so **114 trials/s** on 2 idle "
                      "cores", text)


class Preset(unittest.TestCase):
    def test_reads_type_and_flags_of_the_cache(self):
        with tempfile.TemporaryDirectory() as d:
            build = os.path.join(d, "release")
            os.makedirs(build)
            with open(os.path.join(build, "CMakeCache.txt"), "w", encoding="utf-8") as f:
                f.write("CMAKE_BUILD_TYPE:STRING=Release\n"
                        "CMAKE_CXX_FLAGS_RELEASE:STRING=-O3 -DNDEBUG\n")
            self.assertEqual(pr.preset(build),
                             {"name": "release", "type": "Release", "flags": "-O3 -DNDEBUG"})

    def test_a_missing_benchmark_target_gives_none(self):
        with tempfile.TemporaryDirectory() as d:
            self.assertIsNone(pr.run_benchmark(d, "trial_bench", "."))


class Prediction(unittest.TestCase):
    def test_worked_by_hand(self):
        # t_trial 20 ms, start-up 0.5 s: 12,100 trials take 0.5 + 242 = 242.5 s on one thread
        # (printed to three digits: 242); 25 ms CPU per trial on two threads gives e = 20 / 25
        # = 0.8, so 0.5 + 242 / (2 * 0.8) = 151.75 s (printed: 152).
        rows = [{"kind": "thread pool", "workers": 1, "cpu_ms_per_trial": 20.0,
                 "cpu_startup_s": 0.5},
                {"kind": "thread pool", "workers": 2, "cpu_ms_per_trial": 25.0,
                 "cpu_startup_s": 0.5}]
        text = "\n".join(pr.prediction_section(rows, None))
        self.assertIn("242 s on one thread", text)
        self.assertIn("152 s on two idle cores (e = 0.80", text)

    def test_without_measurements_only_the_formula(self):
        text = "\n".join(pr.prediction_section([], None))
        self.assertIn("T ≈ T_start + C · K · t_trial / (W · e)", text)
        self.assertNotIn("Measured here", text)


class KeptSections(unittest.TestCase):
    def test_the_hand_measured_section_is_carried_over_and_nothing_else(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "performance.md")
            with open(path, "w", encoding="utf-8") as f:
                f.write("# Performance\n\n## The simulation tick\n\nold numbers\n\n"
                        "## The trial loop redesign\n\n| a | b |\n\n"
                        "## The default study\n\nold study\n")
            self.assertEqual(pr.kept_sections(path),
                             ["## The trial loop redesign", "", "| a | b |", "", ""])
            self.assertEqual(pr.kept_sections(os.path.join(d, "missing.md")), [])


if __name__ == "__main__":
    unittest.main()
