"""The paper's claims (§6), each judged per (group, interface[, change of intent]) cell as the
paper reports them, with the pooled figure as a secondary column.

A claim the paper backs with a test holds in a cell when its effect is in the paper's
direction and its test gives p < 0.05 (the largest Bonferroni-adjusted pairwise p, and the
repeated-measures ANOVA when the claim has more than two levels). A claim the paper states
from a figure only ("descriptive") holds in a cell when the 95 % interval of its effect lies
above 0; when every cell's point estimate is in the paper's direction but some interval spans
0 it is "direction only", never "holds". Overall a claim holds when it holds in every cell.

Time-limit trials are censored: their task time and mode switches are where the clock stopped,
not where the task ended. Comparisons of task time and mode switches leave out every trial
pair (the same trial in each compared stage) of which one hit the limit, and count them per
cell. Only the paper's four estimators enter the claims; any other estimator in the database
is ignored here (the figures show it).
"""
import enum
import math

import numpy as np
import pandas as pd

from . import statistics as st
from .loading import PAIR_KEYS

ALPHA = 0.05
PAPER_ESTIMATORS = ["amnesic", "memory", "rbii-1", "rbii-2"]
PROBABILISTIC = ["memory", "rbii-1", "rbii-2"]
STAGES = ["teleop", "rbii-1", "rbii-2"]
CC = "correct_confident_pct"


class Outcome(enum.Enum):
    """A claim in one cell."""
    HOLDS = "holds"
    DIRECTION = "direction"      # the paper's sign, not shown at the level
    AGAINST = "against"          # the other sign
    NO_VARIANCE = "no variance"  # every paired difference the same number: no test
    NO_DATA = "no data"          # fewer than two subjects


class Verdict(enum.Enum):
    """A claim over its cells."""
    HOLDS = "holds"
    PARTLY = "partly"
    DIRECTION = "direction only"
    FAILS = "does not hold"
    NO_DATA = "no data"


class Claim:
    """One claim: its text, whether the paper tests it, the cells it is made in (`split`: some
    of "group", "interface", "coi") and how to measure it (`measure(trials, data)` -> result)."""

    def __init__(self, cid, paper, where, unit, tested, split, measure, select=None):
        self.id, self.paper, self.where, self.unit = cid, paper, where, unit
        self.tested, self.split, self.measure = tested, split, measure
        self.select = select or (lambda t: t)


def empty_result():
    return {"effect": math.nan, "lo": math.nan, "hi": math.nan, "vs": "", "p": math.nan,
            "anova": math.nan, "n": 0, "no_variance": False, "test": "", "censored": {},
            "all_lo_positive": False, "effect_uncensored": math.nan, "censored_trials": []}


def compare(table, pairs, higher, family, anova=True):
    """Paired comparisons of a subjects x levels table: for each (x, y) of `pairs` the claim is
    "x better than y" (higher values better when `higher`). Returns the smallest effect with its
    interval and opponent, the largest Bonferroni-adjusted p (family `family`), the ANOVA over
    the table's columns, and whether every pair's interval lies above 0."""
    r = empty_result()
    r["n"] = len(table)
    r["test"] = "paired t"
    if len(table) == 0:
        return r
    worst, p_max, lo_min, no_var = None, 0.0, math.inf, False
    for x, y in pairs:
        d = (table[x] - table[y]) if higher else (table[y] - table[x])
        m, lo, hi = st.ci95(d.values)
        if st.no_variance(table[x].values, table[y].values):
            no_var = True
        p = st.bonferroni(st.paired_p(table[x].values, table[y].values), family)
        p_max = math.nan if math.isnan(p) or math.isnan(p_max) else max(p_max, p)
        lo_min = min(lo_min, lo) if not math.isnan(lo) else math.nan
        if worst is None or m < worst[0]:
            worst = (m, lo, hi, y if x == pairs[0][0] else x)
    r.update({"effect": worst[0], "lo": worst[1], "hi": worst[2], "vs": worst[3], "p": p_max,
              "no_variance": no_var,
              "all_lo_positive": not math.isnan(lo_min) and lo_min > 0})
    if anova and table.shape[1] > 2:
        r["anova"] = st.rm_anova(table.values)
    return r


def subject_table(trials, value_of, levels):
    """Subjects x levels: each subject's mean over its trials of each level (`value_of(level)`
    gives (rows, column)); subjects missing a level are left out."""
    cols = {}
    for level in levels:
        rows, col = value_of(level)
        if col not in rows:
            return pd.DataFrame()
        cols[level] = rows.groupby("subject")[col].mean()
    return pd.DataFrame(cols).reindex(columns=levels).dropna()


def estimator_measure(metric, better, others, higher, levels, coi=None, reverse=False):
    """An estimator comparison on stage one (`coi`: 0, 1 or None for all trials); `reverse`:
    every one of `others` better than `better` (C1: amnesic worst)."""
    def measure(trials, data):
        t = trials[trials.stage == "teleop"]
        if coi is not None:
            t = t[t.coi == coi]
        table = subject_table(t, lambda e: (t, f"{e}.{metric}"), levels)
        pairs = [(o, better) for o in others] if reverse else [(better, o) for o in others]
        k = len(levels)
        return compare(table, pairs, higher, k * (k - 1) // 2)
    return measure


def censored_pairs(trials, stages):
    """The trial keys of which some stage in `stages` hit the time limit, and per stage the
    number of its time-limit trials."""
    t = trials[trials.stage.isin(stages)]
    limit = t[t.status == "time-limit"]
    keys = set(map(tuple, limit[PAIR_KEYS].values.tolist()))
    counts = {s: int((limit.stage == s).sum()) for s in stages}
    return keys, counts, [trial_name(r) for r in limit.to_dict("records")]


def trial_name(row):
    """A trial as the report names it: "novice-joystick-03 task2 change of intent (rbii-1)"."""
    what = "change of intent" if row["coi"] == 1 else f"goal {row['goal']}"
    return f"{row['subject']} {row['task']} {what} ({row['stage']})"


def drop_keys(trials, keys):
    if not keys:
        return trials
    mask = [tuple(k) not in keys for k in trials[PAIR_KEYS].values.tolist()]
    return trials[mask]


def stage_measure(metric, worse, others, levels):
    """A stage comparison of `metric`, lower being better: each of `others` better than `worse`
    (assistance faster than teleoperation), with
    censored trial pairs left out; `effect_uncensored` is the effect with them."""
    def measure(trials, data):
        t = trials[trials.stage.isin(levels)]
        keys, counts, names = censored_pairs(t, levels)
        kept = drop_keys(t, keys)
        pairs = [(o, worse) for o in others]
        k = len(levels)
        table = subject_table(kept, lambda s: (kept[kept.stage == s], metric), levels)
        r = compare(table, pairs, False, k * (k - 1) // 2)
        full = subject_table(t, lambda s: (t[t.stage == s], metric), levels)
        r["effect_uncensored"] = compare(full, pairs, False, 1, anova=False)["effect"] \
            if len(full) else math.nan
        r["censored"] = counts
        r["censored_trials"] = names
        return r
    return measure


def own_beta_measure(trials, data):
    """C8: per subject, stage-one RBII-2 log-loss under the subject's own β* against (a) the
    mean under the other subjects' β* of its interface and (b) the best single population β:
    the β* of the median subject among the others of its interface (the lower median)."""
    cross, s = data["cross"], data["subjects"].set_index("subject")
    subjects = set(trials.subject)
    rows = {}
    for subject, g in cross.groupby("subject", sort=True):
        if subject not in subjects:
            continue
        same = g.beta_subject.map(s.interface) == s.interface[subject]
        own = g[g.beta_subject == subject].log_loss
        others = g[same & (g.beta_subject != subject)]
        if not len(own) or not len(others):
            continue
        ordered = others.sort_values(["beta", "beta_subject"])
        median = ordered.iloc[(len(ordered) - 1) // 2]
        rows[subject] = {"own": float(own.iloc[0]), "others": float(others.log_loss.mean()),
                         "population": float(median.log_loss)}
    table = pd.DataFrame.from_dict(rows, orient="index", columns=["own", "others", "population"])
    r = compare(table, [("own", "others"), ("own", "population")], False, 2, anova=False)
    if r["vs"] == "others":
        r["vs"] = "other subjects' beta*"
    elif r["vs"] == "population":
        r["vs"] = "population beta"
    return r


def beta_interface_measure(trials, data):
    """C9: β* of joystick subjects against Sip-N-Puff subjects, on medians: the Hodges-Lehmann
    shift (the median of every joystick - Sip-N-Puff difference) with its distribution-free
    95 % interval, and the Mann-Whitney U test's p. A few Sip-N-Puff fits near the top of the
    search range would dominate a mean."""
    s = data["subjects"]
    s = s[s.subject.isin(set(trials.subject))]
    a, b = s[s.interface == "joystick"].beta_star, s[s.interface == "sip-n-puff"].beta_star
    r = empty_result()
    r["effect"], r["lo"], r["hi"] = st.hodges_lehmann(a.values, b.values)
    r["p"] = st.mann_whitney(a.values, b.values)[1]
    r["n"], r["test"] = len(a) + len(b), "Mann-Whitney"
    r["all_lo_positive"] = not math.isnan(r["lo"]) and r["lo"] > 0
    return r


def interface_time_measure(trials, data):
    """C10: stage-one task time, Sip-N-Puff minus joystick subjects (Welch), time-limit trials
    left out and counted."""
    t = trials[trials.stage == "teleop"]
    limit = t.status == "time-limit"
    kept = t[~limit]
    means = kept.groupby("subject")["task.time_s"].mean()
    iface = t.groupby("subject")["interface"].first()
    r = empty_result()
    a, b = means[iface.reindex(means.index) == "sip-n-puff"], \
        means[iface.reindex(means.index) == "joystick"]
    r["effect"], r["lo"], r["hi"], r["p"] = st.welch(a.values, b.values)
    r["n"], r["test"] = len(a) + len(b), "Welch t"
    r["censored"] = {"teleop": int(limit.sum())}
    r["censored_trials"] = [trial_name(x) for x in t[limit].to_dict("records")]
    r["all_lo_positive"] = not math.isnan(r["lo"]) and r["lo"] > 0
    return r


def change_log_loss_measure(trials, data):
    """C15: every probabilistic estimator's log-loss higher with a change of intent."""
    t = trials[trials.stage == "teleop"]
    cols = {}
    for e in PROBABILISTIC:
        for coi in (0, 1):
            sub = t[t.coi == coi]
            if f"{e}.log_loss" in sub:
                cols[f"{e}:{coi}"] = sub.groupby("subject")[f"{e}.log_loss"].mean()
    table = pd.DataFrame(cols).dropna()
    if table.empty:
        return empty_result()
    r = compare(table, [(f"{e}:1", f"{e}:0") for e in PROBABILISTIC], True, len(PROBABILISTIC),
                anova=False)
    r["vs"] = r["vs"].split(":")[0]
    return r


CLAIMS = [
    Claim("C1", "Amnesic inference is worst on % correct-confident (every other estimator "
          "better, p < 0.001)", "stage one, all trials", "pp", True, ["group", "interface"],
          estimator_measure(CC, "amnesic", ["memory", "rbii-1", "rbii-2"], True,
                            PAPER_ESTIMATORS, reverse=True)),
    Claim("C2", "RBII-2 is best on change-of-intent trials (% correct-confident, Fig. 6)",
          "stage one, change of intent", "pp", False, ["group", "interface"],
          estimator_measure(CC, "rbii-2", ["amnesic", "memory", "rbii-1"], True,
                            PAPER_ESTIMATORS, coi=1)),
    Claim("C3", "RBII-2 has the lowest log-loss on change-of-intent trials (vs memory p < 0.01, "
          "Figs. 7, 8)", "stage one, change of intent", "nats", True, ["group", "interface"],
          estimator_measure("log_loss", "rbii-2", ["memory", "rbii-1"], False, PROBABILISTIC,
                            coi=1)),
    Claim("C4", "Memory-based is best without change of intent (% correct-confident, Fig. 6)",
          "stage one, no change of intent", "pp", False, ["group", "interface"],
          estimator_measure(CC, "memory", ["amnesic", "rbii-1", "rbii-2"], True,
                            PAPER_ESTIMATORS, coi=0)),
    Claim("C5", "Memory-based has the lowest log-loss without change of intent (Fig. 7)",
          "stage one, no change of intent", "nats", False, ["group", "interface"],
          estimator_measure("log_loss", "memory", ["rbii-1", "rbii-2"], False, PROBABILISTIC,
                            coi=0)),
    Claim("C6", "RBII-2 consistently outperforms RBII-1 (% correct-confident, Fig. 6)",
          "stage one, all trials", "pp", False, ["group", "interface"],
          estimator_measure(CC, "rbii-2", ["rbii-1"], True, ["rbii-1", "rbii-2"])),
    Claim("C7", "RBII-2 has lower log-loss than RBII-1 (Figs. 7, 8)", "stage one, all trials",
          "nats", False, ["group", "interface"],
          estimator_measure("log_loss", "rbii-2", ["rbii-1"], False, ["rbii-1", "rbii-2"])),
    Claim("C8", "A subject's own beta* gives lower log-loss than the other subjects' beta* "
          "(p < 0.001, Fig. 9), and than the best single population beta",
          "stage one, all trials", "nats", True, ["group", "interface"], own_beta_measure),
    Claim("C9", "beta* is higher for 3-axis joystick than for Sip-N-Puff subjects (§6.3.2; "
          "Hodges-Lehmann shift, Mann-Whitney)", "all subjects (between interfaces)", "1/rad",
          False, [], beta_interface_measure),
    Claim("C10", "Sip-N-Puff is slower than the joystick (task time, p < 0.05, Fig. 10)",
          "stage one (between interfaces)", "s", True, ["group"], interface_time_measure),
    Claim("C11", "Assistance (RBII-1 and RBII-2) is faster than teleoperation in all scenarios "
          "(p < 0.001, Fig. 10)", "stages one and two", "s", True,
          ["group", "interface", "coi"], stage_measure("task.time_s", "teleop",
                                                       ["rbii-1", "rbii-2"], STAGES)),
    Claim("C12", "Assistance (RBII-1 and RBII-2) needs fewer mode switches than teleoperation "
          "(p < 0.001, Fig. 10)", "stages one and two", "switches", True,
          ["group", "interface", "coi"], stage_measure("task.mode_switches", "teleop",
                                                       ["rbii-1", "rbii-2"], STAGES)),
    Claim("C13", "RBII-2 assistance is faster than RBII-1 (p < 0.05 for the subjects without "
          "motor impairment, Fig. 10)", "stage two, novice subjects", "s", True, ["interface"],
          stage_measure("task.time_s", "rbii-1", ["rbii-2"], ["rbii-1", "rbii-2"]),
          select=lambda t: t[t.group == "novice"]),
    Claim("C14", "RBII-2 assistance needs fewer mode switches than RBII-1 (not significant in "
          "the paper)", "stage two", "switches", False, ["group", "interface"],
          stage_measure("task.mode_switches", "rbii-1", ["rbii-2"], ["rbii-1", "rbii-2"])),
    Claim("C15", "For every approach log-loss is higher with a change of intent (p < 0.001, "
          "Fig. 8)", "stage one, per estimator (smallest shown)", "nats", True,
          ["group", "interface"], change_log_loss_measure),
    Claim("C16", "Memory-based inference is more often confidently wrong than RBII "
          "(% incorrect-confident, §7)", "stage one", "pp", False,
          ["group", "interface", "coi"],
          estimator_measure("incorrect_confident_pct", "memory", ["rbii-1", "rbii-2"], True,
                            PAPER_ESTIMATORS)),
]

INTENT_NAMES = {0: "no change", 1: "change"}


def cell_name(cell):
    """A cell's name: "novice, joystick, change"."""
    parts = []
    for k in ("group", "interface", "coi"):
        if k in cell:
            parts.append(INTENT_NAMES[cell[k]] if k == "coi" else str(cell[k]))
    return ", ".join(parts) if parts else "all subjects"


def cells_of(claim, trials, groups, interfaces):
    """The cells of `claim` present in `trials`: dicts of the split keys."""
    values = {"group": groups, "interface": interfaces, "coi": [0, 1]}
    cells = [{}]
    for key in claim.split:
        cells = [dict(c, **{key: v}) for c in cells for v in values[key]]
    out = []
    for c in cells:
        sub = select_cell(trials, c)
        if len(sub):
            out.append(c)
    return out


def select_cell(trials, cell):
    t = trials
    for key, v in cell.items():
        t = t[t[key] == v]
    return t


def cell_outcome(claim, r):
    if r["n"] < 2 or math.isnan(r["effect"]):
        return Outcome.NO_DATA
    if r["no_variance"] and math.isnan(r["p"]) and (claim.tested or r["effect"] <= 0):
        return Outcome.NO_VARIANCE
    if claim.tested:
        sig = not math.isnan(r["p"]) and r["p"] < ALPHA and \
            (math.isnan(r["anova"]) or r["anova"] < ALPHA)
        if r["effect"] > 0 and sig:
            return Outcome.HOLDS
    elif r["effect"] > 0 and r["all_lo_positive"]:
        return Outcome.HOLDS
    return Outcome.DIRECTION if r["effect"] > 0 else Outcome.AGAINST


def verdict_of(claim, outcomes):
    judged = [o for o in outcomes if o != Outcome.NO_DATA]
    if not judged:
        return Verdict.NO_DATA
    holding = sum(1 for o in judged if o == Outcome.HOLDS)
    if holding == len(judged):
        return Verdict.HOLDS
    if holding:
        return Verdict.PARTLY
    if not claim.tested and all(o == Outcome.DIRECTION for o in judged):
        return Verdict.DIRECTION
    return Verdict.FAILS


def panels(subjects):
    groups = [g for g in ["novice", "end-user"] if g in set(subjects.grp)]
    groups += sorted(set(subjects.grp) - set(groups))
    interfaces = [i for i in ["joystick", "sip-n-puff"] if i in set(subjects.interface)]
    return groups, interfaces


def evaluate(data):
    """Every claim: a list of dicts with the claim, its cells (cell, result, outcome), the pooled
    result and outcome, and the verdict with the count of cells that hold."""
    trials = data["trials"]
    trials = trials[trials.stage != "training"]
    groups, interfaces = panels(data["subjects"])
    rows = []
    for claim in CLAIMS:
        chosen = claim.select(trials)
        cells = []
        for c in cells_of(claim, chosen, groups, interfaces):
            r = claim.measure(select_cell(chosen, c), data)
            cells.append({"cell": c, "name": cell_name(c), "result": r,
                          "outcome": cell_outcome(claim, r)})
        pooled = claim.measure(chosen, data) if len(chosen) else empty_result()
        outcomes = [c["outcome"] for c in cells]
        rows.append({"claim": claim, "cells": cells, "pooled": pooled,
                     "pooled_outcome": cell_outcome(claim, pooled),
                     "verdict": verdict_of(claim, outcomes),
                     "holding": sum(1 for o in outcomes if o == Outcome.HOLDS),
                     "judged": sum(1 for o in outcomes if o != Outcome.NO_DATA)})
    return rows


def verdict_text(row, short=False):
    """The verdict as the report prints it ("holds in 2 of 4 cells"; short: "2/4 cells")."""
    v = row["verdict"]
    if v == Verdict.PARTLY:
        return (f"{row['holding']}/{row['judged']} cells" if short else
                f"holds in {row['holding']} of {row['judged']} cells")
    return v.value


def own_other(data):
    """Per subject: the mean stage-one log-loss under its own β* and, averaged, under the β* of
    every other subject of the same interface (Fig. 9)."""
    cross = data["cross"]
    s = data["subjects"].set_index("subject")
    out = []
    for subject, g in cross.groupby("subject", sort=True):
        own = g[g.beta_subject == subject].log_loss
        others = g[(g.beta_subject != subject) &
                   (g.beta_subject.map(s.interface) == s.interface[subject])].log_loss
        if len(own) and len(others):
            out.append({"subject": subject, "interface": s.interface[subject],
                        "group": s.grp[subject], "own": float(own.iloc[0]),
                        "other": float(others.mean())})
    return pd.DataFrame(out, columns=["subject", "interface", "group", "own", "other"])
