"""Unit tests of the study report's statistics (tools/studyreport/statistics.py), its claim
logic and the shared plot style, against values worked by hand or by scipy / statsmodels.
Run: /usr/bin/python3 -m unittest discover -s tests/tools/python (ctest: python.study_report)."""
import math
import os
import sys
import unittest
import warnings

import numpy as np
import pandas as pd

TOOLS = os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "..", "tools")
sys.path.insert(0, os.path.abspath(TOOLS))

import telos_plot_style as style  # noqa: E402
from studyreport import claims as cl  # noqa: E402
from studyreport import robustness as rb  # noqa: E402
from studyreport import statistics as st  # noqa: E402
from studyreport.loading import with_memory_from  # noqa: E402


class Intervals(unittest.TestCase):
    def test_ci95_by_hand(self):
        # mean 2, s.d. 1, t(0.975, 2) = 4.302652729911275: half width 4.3027 / sqrt(3).
        m, lo, hi = st.ci95([1.0, 2.0, 3.0])
        h = 4.302652729911275 / math.sqrt(3)
        self.assertAlmostEqual(m, 2.0)
        self.assertAlmostEqual(lo, 2.0 - h, places=10)
        self.assertAlmostEqual(hi, 2.0 + h, places=10)

    def test_ci95_of_one_value_has_no_bounds(self):
        m, lo, hi = st.ci95([4.0])
        self.assertEqual(m, 4.0)
        self.assertTrue(math.isnan(lo) and math.isnan(hi))


class PairedTest(unittest.TestCase):
    def test_by_hand(self):
        # d = (1, 2, 2): mean 5/3, s.d. sqrt(1/3), t = 5 on 2 d.f.; with 2 d.f. the two-sided p
        # is 1 - t / sqrt(2 + t^2) = 1 - 5 / sqrt(27).
        p = st.paired_p([1.0, 2.0, 3.0], [0.0, 0.0, 1.0])
        self.assertAlmostEqual(p, 1.0 - 5.0 / math.sqrt(27.0), places=12)

    def test_constant_differences_have_no_variance(self):
        a, b = [1.0, 2.0, 3.0], [0.5, 1.5, 2.5]
        self.assertTrue(st.no_variance(a, b))
        self.assertTrue(math.isnan(st.paired_p(a, b)))
        self.assertTrue(math.isnan(st.paired_p(a, a)))  # all differences 0: no variance either

    def test_one_pair_is_no_test(self):
        self.assertTrue(math.isnan(st.paired_p([1.0], [0.0])))
        self.assertFalse(st.no_variance([1.0], [0.0]))


class BetweenTests(unittest.TestCase):
    def test_welch_against_scipy(self):
        from scipy import stats
        a, b = [1.0, 2.0, 3.0], [4.0, 5.0, 6.0, 7.0]
        effect, lo, hi, p = st.welch(a, b)
        self.assertAlmostEqual(effect, 2.0 - 5.5)
        self.assertAlmostEqual(p, stats.ttest_ind(a, b, equal_var=False).pvalue, places=12)
        # Welch-Satterthwaite: va = 1/3, vb = (5/3)/4; d.f. = (va + vb)^2 / (va^2/2 + vb^2/3).
        va, vb = 1.0 / 3.0, (5.0 / 3.0) / 4.0
        dof = (va + vb) ** 2 / (va ** 2 / 2 + vb ** 2 / 3)
        h = stats.t.ppf(0.975, dof) * math.sqrt(va + vb)
        self.assertAlmostEqual(lo, -3.5 - h, places=10)
        self.assertAlmostEqual(hi, -3.5 + h, places=10)

    def test_mann_whitney_exact_by_hand(self):
        # (1, 2, 3) all below (4, 5, 6): U = 0, exact two-sided p = 2 / C(6, 3) = 0.1.
        effect, p = st.mann_whitney([1.0, 2.0, 3.0], [4.0, 5.0, 6.0])
        self.assertEqual(effect, -3.0)
        self.assertAlmostEqual(p, 0.1, places=12)

    def test_u_distribution_by_hand_and_by_enumeration(self):
        # m = n = 2: the C(4, 2) = 6 orderings give U = 0, 1, 2, 2, 3, 4.
        self.assertEqual(st.u_counts(2, 2), [1, 1, 2, 1, 1])
        # Every ordering of 4 + 5 values: U = pairs with the first sample above the second.
        import itertools
        counts = [0] * 21
        for first in itertools.combinations(range(9), 4):
            counts[sum(1 for x in first for y in set(range(9)) - set(first) if x > y)] += 1
        self.assertEqual(st.u_counts(4, 5), counts)
        # The 5 % two-sided critical U of the printed tables for m = n = 5 is 2.
        c = st.u_counts(5, 5)
        self.assertLessEqual(sum(c[:3]) / 252, 0.025)
        self.assertGreater(sum(c[:4]) / 252, 0.025)

    def test_hodges_lehmann_by_hand(self):
        # Differences (5..8) - (1..4): 1, 2, 2, 3, 3, 3, 4 x 4, 5, 5, 5, 6, 6, 7; median 4.
        # m = n = 4: P(U <= 0) = 1/70 <= 0.025 < P(U <= 1) = 2/70, so k = 1: [min, max].
        self.assertEqual(st.hodges_lehmann([5.0, 6.0, 7.0, 8.0], [1.0, 2.0, 3.0, 4.0]),
                         (4.0, 1.0, 7.0))
        # m = n = 3: P(U <= 0) = 1/20 > 0.025: no interval at 95 %.
        shift, lo, hi = st.hodges_lehmann([1.0, 2.0, 3.0], [4.0, 5.0, 6.0])
        self.assertEqual(shift, -3.0)
        self.assertTrue(math.isnan(lo) and math.isnan(hi))

    def test_hodges_lehmann_interval_excludes_zero_when_the_exact_test_rejects(self):
        from scipy import stats
        rng = np.random.default_rng(11)
        agree = {True: 0, False: 0}
        for _ in range(100):
            a, b = rng.normal(size=7) + rng.uniform(0.0, 2.5), rng.normal(size=8)
            _, lo, hi = st.hodges_lehmann(a, b)
            rejects = stats.mannwhitneyu(a, b, method="exact").pvalue <= 0.05
            self.assertEqual(lo > 0 or hi < 0, rejects)
            agree[rejects] += 1
        self.assertGreater(min(agree.values()), 10)  # both outcomes were exercised

    def test_hodges_lehmann_normal_approximation_for_many_pairs(self):
        # 40 x 40 = 1600 pairs: k = floor(800 - 1.959964 * sqrt(1600 * 81 / 12)) = 596.
        a, b = np.arange(40.0) + 0.5, np.arange(40.0)
        d = np.sort(np.subtract.outer(a, b).ravel())
        self.assertEqual(st.hodges_lehmann(a, b), (0.5, d[595], d[1600 - 596]))

    def test_mann_whitney_all_equal_is_no_test(self):
        effect, p = st.mann_whitney([2.0, 2.0], [2.0, 2.0, 2.0])
        self.assertEqual(effect, 0.0)
        self.assertTrue(math.isnan(p))


class RepeatedMeasuresAnova(unittest.TestCase):
    TABLE = [[1.0, 2.0, 4.0], [2.0, 2.5, 3.5], [0.5, 2.0, 3.0], [1.5, 3.5, 4.5]]

    def test_by_hand(self):
        # Grand mean 2.5; level means (1.25, 2.5, 3.75): SS_levels = 4 * 3.125 = 12.5;
        # subject means (7/3, 8/3, 11/6, 19/6): SS_subjects = 3 * 17/18 = 17/6;
        # SS_total = 16.5 => SS_error = 7/6; F = (12.5 / 2) / ((7/6) / 6) = 225/7 on (2, 6).
        from scipy import stats
        self.assertAlmostEqual(st.rm_anova(self.TABLE), stats.f.sf(225.0 / 7.0, 2, 6), places=12)

    def test_against_statsmodels(self):
        from statsmodels.stats.anova import AnovaRM
        long = pd.DataFrame([{"subject": s, "level": k, "y": v}
                             for s, row in enumerate(self.TABLE) for k, v in enumerate(row)])
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            expected = AnovaRM(long, "y", "subject", within=["level"]).fit()
        self.assertAlmostEqual(st.rm_anova(self.TABLE),
                               float(expected.anova_table["Pr > F"].iloc[0]), places=10)

    def test_no_residual_variance_is_no_test(self):
        self.assertTrue(math.isnan(st.rm_anova([[1.0, 2.0], [3.0, 4.0]])))
        self.assertTrue(math.isnan(st.rm_anova([[1.0, 2.0]])))

    def test_bonferroni(self):
        self.assertAlmostEqual(st.bonferroni(0.01, 3), 0.03)
        self.assertEqual(st.bonferroni(0.5, 3), 1.0)
        self.assertTrue(math.isnan(st.bonferroni(math.nan, 3)))


class ClaimLogic(unittest.TestCase):
    def claim(self, tested):
        return cl.Claim("CX", "", "", "", tested, [], None)

    def test_compare_smallest_effect_largest_p(self):
        t = pd.DataFrame({"a": [3.0, 4.0, 5.0, 6.0], "b": [1.0, 1.5, 3.0, 3.0],
                          "c": [2.0, 3.5, 4.0, 5.5]})
        r = cl.compare(t, [("a", "b"), ("a", "c")], True, 3)
        self.assertEqual(r["vs"], "c")
        self.assertAlmostEqual(r["effect"], 0.75)
        p_b = st.paired_p(t.a, t.b) * 3
        p_c = min(1.0, st.paired_p(t.a, t.c) * 3)
        self.assertAlmostEqual(r["p"], max(p_b, p_c))
        self.assertFalse(r["no_variance"])

    def test_constant_difference_is_reported_as_no_variance(self):
        t = pd.DataFrame({"a": [2.0, 3.0, 4.0], "b": [1.0, 2.0, 3.0]})
        r = cl.compare(t, [("a", "b")], True, 1)
        self.assertTrue(r["no_variance"])
        self.assertTrue(math.isnan(r["p"]))
        self.assertEqual(cl.cell_outcome(self.claim(True), r), cl.Outcome.NO_VARIANCE)

    def test_descriptive_claim_never_holds_on_an_interval_spanning_zero(self):
        t = pd.DataFrame({"a": [1.0, 0.0, 2.0], "b": [0.0, 0.5, 0.0]})
        r = cl.compare(t, [("a", "b")], True, 1)
        self.assertGreater(r["effect"], 0)
        self.assertLess(r["lo"], 0)
        self.assertEqual(cl.cell_outcome(self.claim(False), r), cl.Outcome.DIRECTION)
        self.assertEqual(cl.verdict_of(self.claim(False), [cl.Outcome.DIRECTION] * 2),
                         cl.Verdict.DIRECTION)
        self.assertEqual(cl.verdict_of(self.claim(True), [cl.Outcome.DIRECTION] * 2),
                         cl.Verdict.FAILS)

    def test_verdict_over_cells(self):
        c = self.claim(True)
        self.assertEqual(cl.verdict_of(c, [cl.Outcome.HOLDS, cl.Outcome.NO_DATA]), cl.Verdict.HOLDS)
        self.assertEqual(cl.verdict_of(c, [cl.Outcome.HOLDS, cl.Outcome.AGAINST]),
                         cl.Verdict.PARTLY)
        self.assertEqual(cl.verdict_of(c, [cl.Outcome.NO_DATA]), cl.Verdict.NO_DATA)

    def test_beta_between_interfaces_is_judged_on_its_shift_interval(self):
        def result(joystick, sip):
            betas = [("joystick", b) for b in joystick] + [("sip-n-puff", b) for b in sip]
            subjects = pd.DataFrame([{"subject": f"s{k}", "interface": i, "beta_star": b}
                                     for k, (i, b) in enumerate(betas)])
            trials = pd.DataFrame({"subject": subjects.subject})
            return cl.beta_interface_measure(trials, {"subjects": subjects})
        c9 = next(c for c in cl.CLAIMS if c.id == "C9")
        # Every joystick beta* above every Sip-N-Puff one (m = n = 5, k = 3): of the 25
        # differences 0.25, 0.5, 1, 1.25, 1.5, 2, 2, 2.25, 2.5, 3, 3, 3, 3.25, ..., 6, 6, 7 the
        # 13th is 3.25, the 3rd smallest 1 and the 3rd largest 6.
        r = result([4.0, 5.0, 6.0, 7.0, 8.0], [1.0, 2.0, 3.0, 3.5, 3.75])
        self.assertEqual((r["effect"], r["lo"], r["hi"]), (3.25, 1.0, 6.0))
        self.assertEqual(cl.cell_outcome(c9, r), cl.Outcome.HOLDS)
        # One Sip-N-Puff fit at the top of the range: the shift stays positive (0.5) but its
        # interval spans 0: direction only.
        r = result([2.0, 5.0, 6.0, 1.0, 8.0], [1.5, 2.5, 3.0, 3.5, 20.0])
        self.assertGreater(r["effect"], 0)
        self.assertLess(r["lo"], 0)
        self.assertEqual(cl.cell_outcome(c9, r), cl.Outcome.DIRECTION)

    def test_own_beta_against_others_and_the_population_beta(self):
        # Three joystick subjects with beta* 1, 2, 9 and one Sip-N-Puff subject (ignored as
        # "other" for them). For s1 the others are s2 (beta 2) and s3 (beta 9): their mean loss
        # (0.6 + 1.0) / 2 = 0.8, the population beta the lower median of (2, 9) = s2's: 0.6.
        subjects = pd.DataFrame({"subject": ["s1", "s2", "s3", "p1"],
                                 "interface": ["joystick"] * 3 + ["sip-n-puff"],
                                 "beta_star": [1.0, 2.0, 9.0, 0.5]})
        loss = {"s1": {"s1": 0.5, "s2": 0.6, "s3": 1.0, "p1": 0.1},
                "s2": {"s1": 0.7, "s2": 0.4, "s3": 0.9, "p1": 0.1},
                "s3": {"s1": 0.8, "s2": 0.7, "s3": 0.6, "p1": 0.1}}
        beta = dict(zip(subjects.subject, subjects.beta_star))
        cross = pd.DataFrame([{"subject": s, "beta_subject": o, "beta": beta[o], "log_loss": v}
                              for s, row in loss.items() for o, v in row.items()])
        trials = pd.DataFrame({"subject": ["s1", "s2", "s3"]})
        r = cl.own_beta_measure(trials, {"cross": cross, "subjects": subjects})
        # Gains over the others' mean: 0.3, 0.4, 0.15 (mean 0.85/3); over the population beta
        # (s1: s2's 0.6; s2: s1's 0.7; s3: s1's 0.8): 0.1, 0.3, 0.2 (mean 0.2, the smaller).
        self.assertEqual(r["vs"], "population beta")
        self.assertAlmostEqual(r["effect"], 0.2)
        self.assertEqual(r["n"], 3)
        p_population = 2 * st.paired_p([0.6, 0.7, 0.8], [0.5, 0.4, 0.6])
        p_others = 2 * st.paired_p([0.8, 0.8, 0.75], [0.5, 0.4, 0.6])
        self.assertAlmostEqual(r["p"], min(1.0, max(p_population, p_others)))

    def test_censored_pairs_leave_the_comparison(self):
        rows = []
        for s in ["s1", "s2", "s3"]:
            for goal in ["g1", "g2"]:
                for stage, time in [("teleop", 10.0), ("rbii-1", 8.0)]:
                    limit = s == "s1" and goal == "g2" and stage == "rbii-1"
                    rows.append({"subject": s, "task": "t", "goal": goal, "coi": 0,
                                 "repetition": "0", "stage": stage,
                                 "status": "time-limit" if limit else "goal-reached",
                                 "task.time_s": 60.0 if limit else time + (s == "s2")})
        t = pd.DataFrame(rows)
        r = cl.stage_measure("task.time_s", "teleop", ["rbii-1"], ["teleop", "rbii-1"])(t, {})
        self.assertEqual(r["censored"], {"teleop": 0, "rbii-1": 1})
        self.assertAlmostEqual(r["effect"], 2.0)  # every kept pair gains 2 s
        self.assertTrue(r["no_variance"])
        # With the censored pair s1 would average (10 - 8 + 10 - 60) / 2 = -24.
        self.assertAlmostEqual(r["effect_uncensored"], (-24.0 + 2.0 + 2.0) / 3)

    def test_lambda_kappa_combination_takes_memory_only(self):
        keys = {"subject": "s", "task": "t", "goal": "g", "coi": 0, "repetition": "0"}
        mine = pd.DataFrame([dict(keys, stage="teleop", **{"memory.log_loss": 1.0,
                                                         "rbii-2.log_loss": 2.0})])
        theirs = pd.DataFrame([dict(keys, stage="teleop", **{"memory.log_loss": 5.0,
                                                           "rbii-2.log_loss": 9.0})])
        out = with_memory_from({"trials": mine, "path": "a"}, {"trials": theirs, "path": "b"})
        self.assertEqual(out["trials"]["memory.log_loss"].iloc[0], 5.0)
        self.assertEqual(out["trials"]["rbii-2.log_loss"].iloc[0], 2.0)


class RobustnessSummary(unittest.TestCase):
    CHOSEN = [("study", "seed 1, λ 100, κ 2", None, {}), ("seed", "seed 9", None, {})] + [
        ("grid", f"λ {l}, κ {k}", None, {"λ": l, "κ": k})
        for k in ("2", "4") for l in ("100", "30", "300") if (l, k) != ("100", "2")]

    def test_a_claim_that_turns_with_lambda_alone_is_named_by_lambda(self):
        turned = [False, False] + [c[3]["λ"] == "300" for c in self.CHOSEN[2:]]
        self.assertEqual(rb.turning_points(self.CHOSEN, turned), ["λ 300 (at every κ)"])

    def test_the_study_column_names_its_operators_and_each_operator_run_has_a_column(self):
        data = {"seed": 1, "path": "/nowhere/study.db",
                "info": {"robustness": "seed-9 seed 9 all-stages\n"
                                       "operator-cal operator cal all-stages\n",
                         "memory_cost_scale": "100", "kappa": "2", "operator": "boltzmann"}}
        chosen = rb.settings(data)
        self.assertEqual([c[1] for c in chosen],
                         ["seed 1, λ 100, κ 2, boltzmann", "seed 9", "operator cal"])
        self.assertEqual([c[0] for c in chosen], ["study", "seed", "operator"])
        del data["info"]["operator"]  # a study run before operator rows named it
        self.assertEqual(rb.settings(data)[0][1], "seed 1, λ 100, κ 2")

    def test_otherwise_the_settings_are_listed(self):
        turned = [False, True] + [c[1] == "λ 30, κ 4" for c in self.CHOSEN[2:]]
        self.assertEqual(rb.turning_points(self.CHOSEN, turned), ["seed 9", "λ 30, κ 4"])


class PlotStyle(unittest.TestCase):
    def test_mean_se(self):
        m, se = style.mean_se([1.0, 2.0, 3.0])
        self.assertAlmostEqual(m, 2.0)
        self.assertAlmostEqual(se, 1.0 / math.sqrt(3.0))

    def test_one_value_has_no_standard_error(self):
        m, se = style.mean_se([4.0, math.nan, None])
        self.assertEqual(m, 4.0)
        self.assertTrue(math.isnan(se))
        self.assertEqual(style.format_se(se), "n/a")
        self.assertEqual(style.error_bars([se, 0.5]), [0.0, 0.5])

    def test_stars(self):
        self.assertEqual([style.stars(p) for p in [0.0005, 0.005, 0.02, 0.2, math.nan]],
                         ["***", "**", "*", "n.s.", ""])

    def test_dodge_is_symmetric(self):
        offsets = [style.dodge(k, 4, 0.8) for k in range(4)]
        self.assertAlmostEqual(sum(offsets), 0.0)
        self.assertAlmostEqual(offsets[1] - offsets[0], 0.2)

    def test_heatmap_text_is_dark_on_light_cells(self):
        self.assertEqual(style.text_color((0.99, 0.91, 0.14, 1.0)), "black")  # viridis yellow
        self.assertEqual(style.text_color((0.27, 0.0, 0.33, 1.0)), "white")  # viridis purple

    def test_one_colour_per_estimator(self):
        self.assertEqual(len({style.color(e) for e in style.ESTIMATORS}), 4)
        extra = style.color("rbii-2-adaptive", ["rbii-2-adaptive"])
        self.assertNotIn(extra, [style.color(e) for e in style.ESTIMATORS])


if __name__ == "__main__":
    unittest.main()
