#!/usr/bin/python3
"""The report of a `telos study` database: report.md, the figures in the style of the paper's
Figs. 6-10 (split by interface and group, with and without change of intent) and the table of
the paper's claims with effect sizes, 95 % intervals, p-values and whether each holds.

  tools/study_report.py --db OUT/study.db --out OUT

Statistics follow the paper (§6): per measure a one-factor repeated-measures ANOVA over the
subjects (statsmodels AnovaRM), then pairwise paired t-tests with Bonferroni adjustment; a
between-subjects comparison (interface) uses Welch's t-test. The unit of analysis is the
subject: each subject's mean over its trials of a condition. Uses Debian's /usr/bin/python3 with
python3-matplotlib, -numpy, -pandas, -scipy and -statsmodels. Same database => same bytes.
"""
import argparse
import itertools
import json
import math
import os
import sqlite3
import sys
import warnings

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pandas as pd  # noqa: E402
from scipy import stats  # noqa: E402
from statsmodels.stats.anova import AnovaRM  # noqa: E402

ESTIMATORS = ["amnesic", "memory", "rbii-1", "rbii-2"]
PROBABILISTIC = ["memory", "rbii-1", "rbii-2"]
COLORS = {"amnesic": "#7f7f7f", "memory": "#1f77b4", "rbii-1": "#ff7f0e", "rbii-2": "#2ca02c",
          "teleop": "#7f7f7f"}
INTERFACE_TITLES = {"joystick": "3-axis joystick", "sip-n-puff": "Sip-N-Puff"}
PROGRESS = list(range(10, 101, 10))
INTENT = [(0, "no change of intent", "no_change"), (1, "change of intent", "change")]


class ReportError(Exception):
    pass


# ---------------------------------------------------------------------------------------------
# Loading


def load(path):
    if not os.path.isfile(path):
        raise ReportError(f"{path}: no such study database")
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        sweep = con.execute("SELECT id, seed, version FROM sweep").fetchone()
        cells = {}
        for cell, key, value in con.execute("SELECT cell, key, value FROM cells ORDER BY cell, axis"):
            cells.setdefault(cell, {})[key] = value
        metrics = {}
        for cell, name, value in con.execute(
                "SELECT cell, name, value FROM metrics ORDER BY cell, position"):
            metrics.setdefault(cell, {})[name] = math.nan if value is None else value
        statuses = dict(con.execute("SELECT cell, status FROM trials ORDER BY cell"))
        subjects = pd.read_sql_query(
            "SELECT subject, position, grp, interface, profile, beta_star, fit_log_loss, "
            "default_log_loss, trajectories FROM subjects ORDER BY position", con)
        params = pd.read_sql_query(
            "SELECT subject, key, value FROM subject_params ORDER BY subject, key", con)
        cross = pd.read_sql_query(
            "SELECT subject, beta_subject, beta, log_loss FROM cross_log_loss "
            "ORDER BY subject, beta_subject", con)
        info = {}
        if con.execute("SELECT count(*) FROM sqlite_master WHERE name = 'study_info'").fetchone()[0]:
            info = dict(con.execute("SELECT key, value FROM study_info"))
        con.close()
    except (sqlite3.Error, TypeError, ValueError, pd.errors.DatabaseError) as e:
        raise ReportError(f"{path}: not a telos study database: {e}") from e
    if sweep is None or subjects.empty:
        raise ReportError(f"{path}: the database holds no study (no subjects)")
    rows = []
    for cell, status in statuses.items():
        c = cells.get(cell, {})
        row = {"cell": cell, "status": status, "subject": c.get("study.subject"),
               "group": c.get("study.group"), "interface": c.get("interface.type"),
               "stage": c.get("study.stage"), "task": c.get("study.task"),
               "goal": c.get("operator.goal"),
               "coi": int(float(c.get("operator.intent.change_probability", "0")))}
        row.update(metrics.get(cell, {}))
        rows.append(row)
    trials = pd.DataFrame(rows)
    return {"id": sweep[0], "seed": sweep[1], "version": sweep[2], "trials": trials,
            "subjects": subjects, "params": params, "cross": cross, "info": info}


# ---------------------------------------------------------------------------------------------
# Statistics


def mean_se(values):
    v = np.asarray([x for x in values if x is not None and not math.isnan(x)], dtype=float)
    if len(v) == 0:
        return math.nan, math.nan
    if len(v) == 1:
        return float(v[0]), math.nan
    return float(v.mean()), float(v.std(ddof=1) / math.sqrt(len(v)))


def err(values):
    """Error bars: a missing standard error (one subject) draws none."""
    return [0.0 if v is None or math.isnan(v) else v for v in values]


def ci95(diffs):
    d = np.asarray(diffs, dtype=float)
    n = len(d)
    m = float(d.mean()) if n else math.nan
    if n < 2:
        return m, math.nan, math.nan
    h = stats.t.ppf(0.975, n - 1) * d.std(ddof=1) / math.sqrt(n)
    return m, m - h, m + h


def paired_p(a, b):
    a, b = np.asarray(a, dtype=float), np.asarray(b, dtype=float)
    if len(a) < 2 or np.allclose(a - b, (a - b)[0]):
        return math.nan if len(a) < 2 else (1.0 if np.allclose(a, b) else 0.0)
    return float(stats.ttest_rel(a, b).pvalue)


def subject_means(trials, value, levels_col, levels):
    """A subjects x levels table of each subject's mean of `value` (NaNs dropped); subjects
    missing a level are left out (the repeated-measures design needs every cell)."""
    t = trials[trials[levels_col].isin(levels)]
    table = t.groupby(["subject", levels_col])[value].mean().unstack(levels_col)
    table = table.reindex(columns=levels).dropna()
    return table


def rm_anova(table):
    """One-factor repeated-measures ANOVA over the columns of a subjects x levels table."""
    if len(table) < 2 or table.shape[1] < 2:
        return math.nan
    if table.shape[1] == 2:
        return paired_p(table.iloc[:, 0], table.iloc[:, 1])
    long = table.reset_index().melt(id_vars="subject", var_name="level", value_name="y")
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        try:
            res = AnovaRM(long, "y", "subject", within=["level"]).fit()
            p = float(res.anova_table["Pr > F"].iloc[0])
        except (ValueError, np.linalg.LinAlgError):
            return math.nan
    return p


def comparison(table, better, others, higher_is_better):
    """`better` against each of `others` (paired): the smallest advantage with its 95 % CI and
    the largest Bonferroni-adjusted p (family: all pairs of the table's levels)."""
    k = table.shape[1]
    family = k * (k - 1) // 2
    worst = None
    for o in others:
        d = (table[better] - table[o]) if higher_is_better else (table[o] - table[better])
        m, lo, hi = ci95(d.values)
        p = paired_p(table[better].values, table[o].values)
        p = min(1.0, p * family) if not math.isnan(p) else math.nan
        if worst is None or m < worst["effect"] or math.isnan(worst["effect"]):
            worst = {"effect": m, "lo": lo, "hi": hi, "vs": o, "p_pair": p}
        worst["p_max"] = max(worst.get("p_max", 0.0), p) if not math.isnan(p) else math.nan
    return worst


# ---------------------------------------------------------------------------------------------
# Claims


def claim_rows(data):
    trials = data["trials"]
    teleop = trials[trials.stage == "teleop"]
    rows = []

    def estimator_table(subset, metric, estimators):
        long = []
        for e in estimators:
            col = f"{e}.{metric}"
            if col not in subset:
                continue
            s = subset[["subject", col]].rename(columns={col: "y"})
            s = s.assign(level=e)
            long.append(s)
        if not long:
            return pd.DataFrame()
        long = pd.concat(long)
        return subject_means(long, "y", "level", estimators)

    def within(cid, paper, subset, metric, estimators, better, others, higher, sig, unit, where):
        table = estimator_table(subset, metric, estimators)
        return finish(cid, paper, table, better, others, higher, sig, unit, where)

    def finish(cid, paper, table, better, others, higher, sig, unit, where):
        if table.empty:
            r = {"effect": math.nan, "lo": math.nan, "hi": math.nan, "vs": "", "p_max": math.nan}
            anova = math.nan
        else:
            r = comparison(table, better, others, higher)
            anova = rm_anova(table)
        p = r["p_max"]
        holds = (not math.isnan(r["effect"]) and r["effect"] > 0 and
                 (not sig or (not math.isnan(p) and p < 0.05 and
                              (math.isnan(anova) or anova < 0.05 or table.shape[1] == 2))))
        return {"id": cid, "paper": paper, "where": where, "effect": r["effect"], "lo": r["lo"],
                "hi": r["hi"], "vs": r["vs"], "p": p, "anova": anova, "n": len(table),
                "unit": unit, "sig": sig, "holds": holds}

    def between(cid, paper, values_a, values_b, sig, unit, where):
        a = np.asarray(values_a, dtype=float)
        b = np.asarray(values_b, dtype=float)
        a, b = a[~np.isnan(a)], b[~np.isnan(b)]
        effect = float(a.mean() - b.mean()) if len(a) and len(b) else math.nan
        lo = hi = p = math.nan
        if len(a) >= 2 and len(b) >= 2:
            va, vb = a.var(ddof=1) / len(a), b.var(ddof=1) / len(b)
            se = math.sqrt(va + vb)
            if se > 0:
                dof = (va + vb) ** 2 / (va ** 2 / (len(a) - 1) + vb ** 2 / (len(b) - 1))
                h = stats.t.ppf(0.975, dof) * se
                lo, hi = effect - h, effect + h
                p = float(stats.ttest_ind(a, b, equal_var=False).pvalue)
        holds = not math.isnan(effect) and effect > 0 and (not sig or (not math.isnan(p) and p < 0.05))
        return {"id": cid, "paper": paper, "where": where, "effect": effect, "lo": lo, "hi": hi,
                "vs": "", "p": p, "anova": math.nan, "n": len(a) + len(b), "unit": unit,
                "sig": sig, "holds": holds}

    nochange = teleop[teleop.coi == 0]
    change = teleop[teleop.coi == 1]
    cc = "correct_confident_pct"
    # C1 is the other way round: every other estimator minus amnesic.
    rows.append(claim_amnesic(estimator_table(teleop, cc, ESTIMATORS), {
        "id": "C1", "paper": "Amnesic inference is worst on % correct-confident (every other "
        "estimator better, p < 0.001)", "where": "stage one, all trials", "effect": math.nan,
        "lo": math.nan, "hi": math.nan, "vs": "", "p": math.nan, "anova": math.nan, "n": 0,
        "unit": "pp", "sig": True, "holds": False}))
    rows.append(within(
        "C2", "RBII-2 is best on change-of-intent trials (% correct-confident, Fig. 6)",
        change, cc, ESTIMATORS, "rbii-2", ["amnesic", "memory", "rbii-1"], True, False, "pp",
        "stage one, change of intent"))
    rows.append(within(
        "C3", "RBII-2 has the lowest log-loss on change-of-intent trials (vs memory p < 0.01, "
        "Figs. 7, 8)", change, "log_loss", PROBABILISTIC, "rbii-2", ["memory", "rbii-1"], False,
        True, "nats", "stage one, change of intent"))
    rows.append(within(
        "C4", "Memory-based is best without change of intent (% correct-confident, Fig. 6)",
        nochange, cc, ESTIMATORS, "memory", ["amnesic", "rbii-1", "rbii-2"], True, False, "pp",
        "stage one, no change of intent"))
    rows.append(within(
        "C5", "Memory-based has the lowest log-loss without change of intent (Fig. 7)",
        nochange, "log_loss", PROBABILISTIC, "memory", ["rbii-1", "rbii-2"], False, False, "nats",
        "stage one, no change of intent"))
    rows.append(within(
        "C6", "RBII-2 consistently outperforms RBII-1 (% correct-confident, Fig. 6)",
        teleop, cc, ["rbii-1", "rbii-2"], "rbii-2", ["rbii-1"], True, False, "pp",
        "stage one, all trials"))
    rows.append(within(
        "C7", "RBII-2 has lower log-loss than RBII-1 (Figs. 7, 8)",
        teleop, "log_loss", ["rbii-1", "rbii-2"], "rbii-2", ["rbii-1"], False, False, "nats",
        "stage one, all trials"))
    rows.append(claim_own_beta(data))
    s = data["subjects"]
    rows.append(between(
        "C9", "beta* is higher for 3-axis joystick than for Sip-N-Puff subjects (§6.3.2)",
        s[s.interface == "joystick"].beta_star, s[s.interface == "sip-n-puff"].beta_star, False,
        "1/rad", "all subjects (between subjects)"))
    per_subject_time = teleop.groupby("subject")["task.time_s"].mean()
    iface = trials.groupby("subject")["interface"].first()
    rows.append(between(
        "C10", "Sip-N-Puff is slower than the joystick (task time, p < 0.05, Fig. 10)",
        per_subject_time[iface == "sip-n-puff"], per_subject_time[iface == "joystick"], True, "s",
        "stage one, all trials (between subjects)"))
    assist_levels = ["teleop", "rbii-1", "rbii-2"]
    main = trials[trials.stage.isin(assist_levels)]
    for cid, metric, unit, text in [
            ("C11", "task.time_s", "s",
             "Assistance (RBII-1 and RBII-2) is faster than teleoperation (p < 0.001, Fig. 10)"),
            ("C12", "task.mode_switches", "switches",
             "Assistance (RBII-1 and RBII-2) needs fewer mode switches than teleoperation "
             "(p < 0.001, Fig. 10)")]:
        table = subject_means(main, metric, "stage", assist_levels)
        r = finish(cid, text, table, "teleop", ["rbii-1", "rbii-2"], True, True, unit,
                   "stages one and two, all trials")
        rows.append(r)
    rows.append(finish("C13", "RBII-2 assistance is faster than RBII-1 (p < 0.05 for the subjects "
                       "without motor impairment, Fig. 10)",
                       subject_means(main[main.group == "novice"], "task.time_s", "stage",
                                     ["rbii-1", "rbii-2"]),
                       "rbii-1", ["rbii-2"], True, True, "s", "stage two, novice subjects"))
    rows.append(finish("C14", "RBII-2 assistance needs fewer mode switches than RBII-1 (not "
                       "significant in the paper)",
                       subject_means(main, "task.mode_switches", "stage", ["rbii-1", "rbii-2"]),
                       "rbii-1", ["rbii-2"], True, False, "switches", "stage two, all subjects"))
    rows.append(claim_change_log_loss(teleop))
    return rows


def claim_amnesic(table, row):
    """C1: every other estimator above amnesic; the smallest margin and the largest p."""
    if table.empty:
        return row
    k = table.shape[1]
    family = k * (k - 1) // 2
    worst = None
    p_max = 0.0
    for o in ["memory", "rbii-1", "rbii-2"]:
        m, lo, hi = ci95((table[o] - table["amnesic"]).values)
        p = paired_p(table[o].values, table["amnesic"].values)
        p = min(1.0, p * family) if not math.isnan(p) else math.nan
        p_max = math.nan if math.isnan(p) or math.isnan(p_max) else max(p_max, p)
        if worst is None or m < worst[0]:
            worst = (m, lo, hi, o)
    anova = rm_anova(table)
    row.update({"effect": worst[0], "lo": worst[1], "hi": worst[2], "vs": worst[3], "p": p_max,
                "anova": anova, "n": len(table)})
    row["holds"] = (worst[0] > 0 and not math.isnan(p_max) and p_max < 0.05 and
                    not math.isnan(anova) and anova < 0.05)
    return row


def own_other(data):
    """Per subject: the mean stage-one log-loss under its own beta* and, averaged, under the
    beta* of every other subject of the same interface."""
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


def claim_own_beta(data):
    t = own_other(data)
    m, lo, hi = ci95((t.other - t.own).values) if len(t) else (math.nan,) * 3
    p = paired_p(t.other.values, t.own.values) if len(t) else math.nan
    holds = not math.isnan(m) and m > 0 and not math.isnan(p) and p < 0.05
    return {"id": "C8", "paper": "A subject's own beta* gives lower log-loss than the other "
            "subjects' beta* (p < 0.001, Fig. 9)", "where": "stage one, all trials",
            "effect": m, "lo": lo, "hi": hi, "vs": "other beta*", "p": p, "anova": math.nan,
            "n": len(t), "unit": "nats", "sig": True, "holds": holds}


def claim_change_log_loss(teleop):
    worst = None
    p_max = 0.0
    n = 0
    for e in PROBABILISTIC:
        col = f"{e}.log_loss"
        table = subject_means(teleop.assign(y=teleop[col]), "y", "coi", [0, 1])
        n = len(table)
        if n == 0:
            continue
        m, lo, hi = ci95((table[1] - table[0]).values)
        p = paired_p(table[1].values, table[0].values)
        p = min(1.0, p * len(PROBABILISTIC)) if not math.isnan(p) else math.nan
        p_max = math.nan if math.isnan(p) or math.isnan(p_max) else max(p_max, p)
        if worst is None or m < worst[0]:
            worst = (m, lo, hi, e)
    if worst is None:
        worst = (math.nan,) * 3 + ("",)
    holds = (not math.isnan(worst[0]) and worst[0] > 0 and not math.isnan(p_max) and
             p_max < 0.05)
    return {"id": "C15", "paper": "For every approach log-loss is higher with a change of intent "
            "(p < 0.001, Fig. 8)", "where": "stage one, per estimator (smallest shown)",
            "effect": worst[0], "lo": worst[1], "hi": worst[2], "vs": worst[3], "p": p_max,
            "anova": math.nan, "n": n, "unit": "nats", "sig": True, "holds": holds}


# ---------------------------------------------------------------------------------------------
# Figures


def layout(fig):
    """Fixed margins: tight_layout costs more than drawing the figure."""
    fig.subplots_adjust(left=0.09, right=0.98, top=0.86, bottom=0.12, wspace=0.22, hspace=0.45)


def save(fig, out_dir, name):
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=72, metadata={"Software": None})
    plt.close(fig)
    return name


def panels(data):
    groups = [g for g in ["novice", "end-user"] if g in set(data["subjects"].grp)]
    groups += sorted(set(data["subjects"].grp) - set(groups))
    interfaces = [i for i in ["joystick", "sip-n-puff"] if i in set(data["subjects"].interface)]
    return groups, interfaces


def grid(groups, interfaces, height=2.6):
    fig, axes = plt.subplots(len(groups), len(interfaces), figsize=(3.6 * len(interfaces),
                             height * len(groups)), squeeze=False, sharex=True)
    return fig, axes


def panel_label(ax, group, interface):
    ax.set_title(f"{group}, {INTERFACE_TITLES.get(interface, interface)}", fontsize=9)


def per_subject_curve(trials, estimator, metric):
    ys = []
    for p in PROGRESS:
        col = f"{estimator}.{metric}_at_{p}"
        if col not in trials:
            ys.append((math.nan, math.nan))
            continue
        ys.append(mean_se(trials.groupby("subject")[col].mean().values))
    return ys


def plot_progress(data, out_dir, metric, estimators, ylabel, fig_no):
    trials = data["trials"]
    teleop = trials[trials.stage == "teleop"]
    groups, interfaces = panels(data)
    names = []
    for coi, label, suffix in INTENT:
        fig, axes = grid(groups, interfaces)
        for r, g in enumerate(groups):
            for c, i in enumerate(interfaces):
                ax = axes[r][c]
                sub = teleop[(teleop.group == g) & (teleop.interface == i) & (teleop.coi == coi)]
                for e in estimators:
                    ys = per_subject_curve(sub, e, metric)
                    ax.errorbar(PROGRESS, [y[0] for y in ys], yerr=err([y[1] for y in ys]),
                                label=e, color=COLORS[e], marker="o", ms=3, lw=1.2, capsize=2)
                panel_label(ax, g, i)
                ax.grid(alpha=0.3)
                if c == 0:
                    ax.set_ylabel(ylabel, fontsize=8)
                if r == len(groups) - 1:
                    ax.set_xlabel("trajectory progress (%)", fontsize=8)
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"Fig. {fig_no}: {ylabel} vs progress, stage one, {label} "
                     "(mean ± s.e. over subjects)", fontsize=9)
        layout(fig)
        names.append(save(fig, out_dir, f"fig{fig_no}_{metric}_{suffix}.png"))
    return names


def plot_log_loss_bars(data, out_dir):
    trials = data["trials"]
    teleop = trials[trials.stage == "teleop"]
    groups, interfaces = panels(data)
    fig, axes = grid(groups, interfaces)
    width = 0.25
    for r, g in enumerate(groups):
        for c, i in enumerate(interfaces):
            ax = axes[r][c]
            for k, e in enumerate(PROBABILISTIC):
                ms = []
                for coi, _, _ in INTENT:
                    sub = teleop[(teleop.group == g) & (teleop.interface == i) & (teleop.coi == coi)]
                    ms.append(mean_se(sub.groupby("subject")[f"{e}.log_loss"].mean().values))
                x = np.arange(len(INTENT)) + (k - 1) * width
                ax.bar(x, [m[0] for m in ms], width, yerr=err([m[1] for m in ms]), label=e,
                       color=COLORS[e], capsize=2)
            ax.set_xticks(range(len(INTENT)))
            ax.set_xticklabels([lab for _, lab, _ in INTENT], fontsize=8)
            panel_label(ax, g, i)
            if c == 0:
                ax.set_ylabel("mean log-loss (nats)", fontsize=8)
            ax.grid(axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Fig. 8: mean log-loss over whole trajectories, stage one (mean ± s.e.)",
                 fontsize=9)
    layout(fig)
    return [save(fig, out_dir, "fig8_mean_log_loss.png")]


def plot_own_beta(data, out_dir):
    t = own_other(data)
    groups, interfaces = panels(data)
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.0))
    ax = axes[0]
    labels, x = [], 0
    for i in interfaces:
        for g in groups:
            sub = t[(t.interface == i) & (t.group == g)]
            if sub.empty:
                continue
            for k, (col, name, color) in enumerate([("own", "own beta*", "#2ca02c"),
                                                    ("other", "other beta* (¬beta*)", "#7f7f7f")]):
                m, se = mean_se(sub[col].values)
                ax.bar(x + (k - 0.5) * 0.38, m, 0.38, yerr=err([se])[0], color=color, capsize=2,
                       label=name if x == 0 else None)
            labels.append(f"{g}\n{INTERFACE_TITLES.get(i, i)}")
            x += 1
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("RBII-2 mean log-loss, stage one", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    ax.set_title("own beta* vs other subjects' beta*", fontsize=9)
    ax = axes[1]
    s = data["subjects"]
    for k, i in enumerate(interfaces):
        for g, marker in zip(groups, ["o", "^", "s", "D"]):
            sub = s[(s.interface == i) & (s.grp == g)]
            jitter = np.linspace(-0.15, 0.15, len(sub)) if len(sub) > 1 else [0.0]
            ax.scatter(k + np.asarray(jitter), sub.beta_star, marker=marker, s=18,
                       label=f"{g}" if k == 0 else None, color=COLORS["rbii-2"] if g == "novice"
                       else "#d62728")
    ax.set_xticks(range(len(interfaces)))
    ax.set_xticklabels([INTERFACE_TITLES.get(i, i) for i in interfaces], fontsize=8)
    ax.set_ylabel("fitted beta* (1/rad)", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    ax.set_title("beta* per subject", fontsize=9)
    fig.suptitle("Fig. 9: benefit of the subject's own rationality index (mean ± s.e.)",
                 fontsize=9)
    layout(fig)
    return [save(fig, out_dir, "fig9_own_vs_other_beta.png")]


def plot_task(data, out_dir):
    trials = data["trials"]
    groups, interfaces = panels(data)
    stages = ["teleop", "rbii-1", "rbii-2"]
    names = []
    for coi, label, suffix in INTENT:
        fig, axes = plt.subplots(2, len(interfaces), figsize=(3.6 * len(interfaces), 5.0),
                                 squeeze=False)
        for r, (metric, ylabel) in enumerate([("task.time_s", "task time (s)"),
                                              ("task.mode_switches", "mode switches")]):
            for c, i in enumerate(interfaces):
                ax = axes[r][c]
                for k, st in enumerate(stages):
                    ms = []
                    for g in groups:
                        sub = trials[(trials.group == g) & (trials.interface == i) &
                                     (trials.coi == coi) & (trials.stage == st)]
                        ms.append(mean_se(sub.groupby("subject")[metric].mean().values))
                    x = np.arange(len(groups)) + (k - 1) * 0.26
                    ax.bar(x, [m[0] for m in ms], 0.26, yerr=err([m[1] for m in ms]),
                           color=COLORS[st if st != "teleop" else "teleop"], capsize=2,
                           label={"teleop": "Teleop", "rbii-1": "RBII-1",
                                  "rbii-2": "RBII-2"}[st])
                ax.set_xticks(range(len(groups)))
                ax.set_xticklabels(groups, fontsize=8)
                ax.set_title(INTERFACE_TITLES.get(i, i), fontsize=9)
                if c == 0:
                    ax.set_ylabel(ylabel, fontsize=8)
                ax.grid(axis="y", alpha=0.3)
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"Fig. 10: task time and mode switches, {label} (mean ± s.e.)", fontsize=9)
        layout(fig)
        names.append(save(fig, out_dir, f"fig10_task_{suffix}.png"))
    return names


# ---------------------------------------------------------------------------------------------
# Report


def fmt(v, digits=3):
    if v is None or (isinstance(v, float) and math.isnan(v)):
        return "–"
    return f"{v:.{digits}g}" if abs(v) < 1e-3 and v != 0 else f"{v:.{digits}f}".rstrip("0").rstrip(
        ".") if abs(v) < 1000 else f"{v:.0f}"


def fmt_p(p):
    if p is None or math.isnan(p):
        return "–"
    if p < 0.001:
        return "< 0.001"
    return f"{p:.3f}"


def cell_table(data):
    """The main within-subject comparisons per (group, interface): effect [95 % CI], p."""
    trials = data["trials"]
    groups, interfaces = panels(data)
    lines = []
    for g in groups:
        for i in interfaces:
            sub = trials[(trials.group == g) & (trials.interface == i)]
            if sub.empty:
                continue
            d = dict(data)
            d["trials"] = sub
            d["subjects"] = data["subjects"][(data["subjects"].grp == g) &
                                             (data["subjects"].interface == i)]
            d["cross"] = data["cross"][data["cross"].subject.isin(d["subjects"].subject)]
            for r in claim_rows(d):
                if r["id"] in ("C9", "C10"):
                    continue  # between interfaces: not defined within one
                lines.append((g, i, r))
    return lines


# Why a claim can come out differently in the simulation: the model's reasons, not the data's.
# Written from the committed default run (docs/reproduction.md); shown for the rows that do not
# hold.
EXPLANATIONS = {
    "C2": "On change-of-intent trials RBII-2 does not beat the memory-based estimator overall "
          "(the per-cell table shows where it wins and where it loses). Two things in the model cause it. (1) The memory-based score of Eq. 15 with an "
          "additive path-length cost is lambda (|p_s - p_g| - |p_t - p_g|) + log P(g): the "
          "length of the path so far is the same for every goal and cancels in the "
          "normalisation, so the estimator remembers only the start point, not the path. After a "
          "change of intent it recovers as soon as the hand's net progress toward the new goal "
          "exceeds that toward the old one, and with lambda = 100 per metre (SPEC §5) a "
          "centimetre of net progress is a factor e: it recovers fast, not slowly as the paper's "
          "memory-based method did — and while it is wrong it is confidently wrong, which the "
          "log-loss punishes (C3) but % correct-confident does not. (2) With the Sip-N-Puff a command is a sign on one axis, so "
          "the action angle to u_r(g) is 0, pi or pi/2 for most goals alike (docs/operator.md, "
          "'1-D commands'); the fitted beta* of Sip-N-Puff subjects is small and RBII-2 is left "
          "with little more than RBII-1's soft proximity term (kappa = 2 per metre), which is "
          "slower to become confident than memory's sharp score.",
    "C3": "RBII-2's log-loss after a change of intent is dominated by how fast the belief "
          "leaves the old goal; see C2 for why the memory-based estimator recovers quickly in "
          "this model.",
    "C8": "The log-loss objective is flat near beta* for rational operators (docs/operator.md, "
          "'flat objective'): beta values a factor of two apart change RBII-2's log-loss by a few "
          "hundredths of a nat, and with eight training trials the fitted beta* carries its own "
          "noise, so the benefit of a subject's own beta* over another's is small.",
    "C9": "The Sip-N-Puff beta* is poorly determined (1-D commands carry little about the goal, "
          "docs/operator.md): a few Sip-N-Puff fits land far up the search range, which inflates "
          "that mean; the medians show the paper's order more clearly than the means.",
    "C10": "Task time depends on the subject's switching time and reaction delay, drawn per "
           "subject; with few subjects the between-subjects test has little power.",
    "C11": "Assistance pulls toward the MAP goal only once confidence passes delta1 = 0.3 "
           "(SPEC §7); where the estimator is rarely confident early, or confidently wrong after "
           "a change of intent, blending can cost time (the arm is pulled toward the old goal).",
    "C12": "See C11: a wrong assisted goal after a change of intent adds corrections and mode "
           "switches.",
    "C13": "RBII-1 and RBII-2 differ only by the action term; where beta* is small (Sip-N-Puff) "
           "they assist almost alike, so the time difference is small against the trial-to-trial "
           "spread.",
    "C15": "Each subject contributes one change-of-intent trial per task; with few subjects or "
           "tasks the paired comparison has little power.",
}

# Rows that hold but differ from the paper in strength or detail: (rows, cell lines, data) ->
# text or None.
def note_c1(rows, cells, data):
    t = data["trials"]
    t = t[t.stage == "teleop"]
    if t["amnesic.correct_confident_pct"].max() > 0:
        return None
    return ("The amnesic estimator is never confident here (0 % correct-confident in every "
            "trial): its normalised hinge scores (Eq. 13, D = 1 m) differ by a few tenths at most "
            "for goals 10-30 cm apart, so its confidence stays below delta1 = 0.3. The claim "
            "holds by a wider margin than in the paper.")


def note_c8(rows, cells, data):
    r = next(r for r in rows if r["id"] == "C8")
    sig = sum(1 for _, _, c in cells if c["id"] == "C8" and c["holds"])
    total = sum(1 for _, _, c in cells if c["id"] == "C8")
    if r["p"] < 0.001 and sig == total:
        return None
    return (f"Weaker than the paper's p < 0.001: the effect is {fmt(r['effect'])} nats (p "
            f"{fmt_p(r['p'])}) and significant in {sig} of {total} (group, interface) cells. The "
            "log-loss objective is flat near beta* (docs/operator.md, 'flat objective'): across "
            "the joystick subjects' beta* RBII-2's stage-one log-loss changes by a few hundredths "
            "of a nat, and eight training trials leave noise in each fit.")


def note_c9(rows, cells, data):
    r = next(r for r in rows if r["id"] == "C9")
    if not math.isnan(r["p"]) and r["p"] < 0.05:
        return None
    s = data["subjects"]
    med = {i: s[s.interface == i].beta_star.median() for i in ["joystick", "sip-n-puff"]}
    return ("The paper gives no test; the difference of means is not significant because "
            "Sip-N-Puff fits are poorly determined (1-D commands, docs/operator.md) and one or a "
            f"few land far up the search range (largest {fmt(s.beta_star.max())}). The medians, "
            f"{fmt(med['joystick'])} (joystick) and {fmt(med['sip-n-puff'])} (Sip-N-Puff), show "
            "the paper's order.")


def note_c14(rows, cells, data):
    r = next(r for r in rows if r["id"] == "C14")
    if math.isnan(r["p"]) or r["p"] >= 0.05:
        return None
    return ("The paper found RBII-2 ahead on mode switches but not significantly; here the "
            "difference is significant (the per-cell table shows which interface carries it; on "
            "the Sip-N-Puff every switch is a hard puff or sip).")


NOTES = [note_c1, note_c8, note_c9, note_c14]


def write_report(data, report_path, fig_dir, figures, command=None):
    rows = claim_rows(data)
    subjects = data["subjects"]
    trials = data["trials"]
    groups, interfaces = panels(data)
    md = []
    md.append("# Study report")
    md.append("")
    md.append(f"Study `{data['id']}`, seed {data['seed']}, telos {data['version']}: "
              f"{len(subjects)} simulated subjects, {len(trials)} trials "
              f"({(trials.stage == 'training').sum()} training, "
              f"{(trials.stage == 'teleop').sum()} stage one, "
              f"{trials.stage.isin(['rbii-1', 'rbii-2']).sum()} stage two). "
              "Written by tools/study_report.py from the study database (docs/study.md).")
    md.append("")
    if command:
        md.append("Made by this command (`telos` being `build/release/tools/telos` after "
                  "`tools/build.sh release`; `--threads` changes no byte of the results):")
        md.append("")
        md.append("```sh")
        md.append(command)
        md.append("```")
        md.append("")
    md.append("## Subjects")
    md.append("")
    md.append("| group | interface | n | beta_true (median) | beta* mean ± s.d. | beta* median | "
              "beta* range | stage-one task time (s) | completed |")
    md.append("|---|---|---|---|---|---|---|---|---|")
    params = data["params"]
    for g in groups:
        for i in interfaces:
            s = subjects[(subjects.grp == g) & (subjects.interface == i)]
            if s.empty:
                continue
            bt = params[(params.key == "beta_true") & params.subject.isin(s.subject)].value
            t = trials[trials.subject.isin(s.subject) & (trials.stage == "teleop")]
            sd = s.beta_star.std(ddof=1) if len(s) > 1 else math.nan
            md.append(f"| {g} | {i} | {len(s)} | {fmt(bt.median() if len(bt) else math.nan)} | "
                      f"{fmt(s.beta_star.mean())} ± {fmt(sd)} | {fmt(s.beta_star.median())} | "
                      f"{fmt(s.beta_star.min())}–{fmt(s.beta_star.max())} | "
                      f"{fmt(t['task.time_s'].mean())} | "
                      f"{fmt(100 * t['task.completed'].mean())} % |")
    md.append("")
    md.append("## Claims")
    md.append("")
    md.append("Effect: the simulated difference in the paper's direction (positive = as the "
              "paper says), the smallest over the comparisons the claim makes (named in *vs*), "
              "with its 95 % interval, over subjects (subject means). p: the largest "
              "Bonferroni-adjusted pairwise p (paired t-test; Welch's t-test between "
              "interfaces); ANOVA: the one-factor repeated-measures ANOVA over all the claim's "
              "levels. A claim of significance holds when the effect is positive and p < 0.05; "
              "a descriptive claim (the paper's figure, no test) when the effect is positive.")
    md.append("")
    md.append("| # | the paper says | data | effect | 95 % CI | vs | p | ANOVA p | n | holds |")
    md.append("|---|---|---|---|---|---|---|---|---|---|")
    for r in rows:
        md.append(f"| {r['id']} | {r['paper']} | {r['where']} | {fmt(r['effect'])} {r['unit']} | "
                  f"[{fmt(r['lo'])}, {fmt(r['hi'])}] | {r['vs']} | {fmt_p(r['p'])} | "
                  f"{fmt_p(r['anova'])} | {r['n']} | "
                  f"{'holds' if r['holds'] else '**does not hold**'} |")
    md.append("")
    failing = [r for r in rows if not r["holds"]]
    if failing:
        md.append("### Where the simulation disagrees, and why")
        md.append("")
        for r in failing:
            why = EXPLANATIONS.get(r["id"], "Too few subjects for the test, or see "
                                   "docs/study.md (not explained for this outcome).")
            md.append(f"* **{r['id']}** — {why}")
        md.append("")
    lines = cell_table(data)
    holding = {r["id"] for r in rows if r["holds"]}
    notes = []
    for note in NOTES:
        cid = "C" + note.__name__.split("_c")[1]
        text = note(rows, lines, data) if cid in holding else None
        if text:
            notes.append((cid, text))
    # Rows that hold overall but not in every (group, interface) cell.
    noted = {cid for cid, _ in notes}
    for r in rows:
        if not r["holds"] or r["id"] in noted:
            continue
        missing = [f"{g}, {i} (n = {c['n']})" for g, i, c in lines
                   if c["id"] == r["id"] and c["n"] > 0 and not c["holds"]]
        if missing:
            notes.append((r["id"], "Holds over all of the claim's subjects but not within " +
                          "; ".join(missing) + " (see the per-cell table)."))
    notes.sort(key=lambda n: int(n[0][1:]))
    if notes:
        md.append("### Rows that hold, with a difference from the paper")
        md.append("")
        for cid, text in notes:
            md.append(f"* **{cid}** — {text}")
        md.append("")
    md.append("## Per group and interface")
    md.append("")
    md.append("The within-subject claims again, per cell (effect [95 % CI], p).")
    md.append("")
    md.append("| # | " + " | ".join(f"{g}, {i}" for g in groups for i in interfaces
                                     if not subjects[(subjects.grp == g) &
                                                     (subjects.interface == i)].empty) + " |")
    cols = [(g, i) for g in groups for i in interfaces
            if not subjects[(subjects.grp == g) & (subjects.interface == i)].empty]
    md.append("|---|" + "---|" * len(cols))
    ids = []
    for _, _, r in lines:
        if r["id"] not in ids:
            ids.append(r["id"])
    for cid in ids:
        cells = []
        for g, i in cols:
            r = next((r for gg, ii, r in lines if gg == g and ii == i and r["id"] == cid), None)
            if r is None or r["n"] == 0:
                cells.append("n/a")
            else:
                mark = "" if r["holds"] else " ✗"
                cells.append(f"{fmt(r['effect'])} [{fmt(r['lo'])}, {fmt(r['hi'])}], "
                             f"p {fmt_p(r['p'])}{mark}")
        md.append(f"| {cid} | " + " | ".join(cells) + " |")
    md.append("")
    md.append("## Figures")
    md.append("")
    for name in figures:
        rel = os.path.relpath(os.path.join(fig_dir, name), os.path.dirname(report_path) or ".")
        md.append(f"![{name}]({rel})")
        md.append("")
    md.append("## Trial outcomes")
    md.append("")
    md.append("| stage | trials | goal reached | time limit | failed |")
    md.append("|---|---|---|---|---|")
    for st in ["training", "teleop", "rbii-1", "rbii-2"]:
        t = trials[trials.stage == st]
        if t.empty:
            continue
        md.append(f"| {st} | {len(t)} | {(t.status == 'goal-reached').sum()} | "
                  f"{(t.status == 'time-limit').sum()} | "
                  f"{(~t.status.isin(['goal-reached', 'time-limit'])).sum()} |")
    md.append("")
    with open(report_path, "w") as f:
        f.write("\n".join(md))
    return rows


def main(argv):
    ap = argparse.ArgumentParser(description=__doc__.split("\n")[0])
    ap.add_argument("--db", required=True, help="the study database (OUT/study.db)")
    ap.add_argument("--out", required=True, help="folder for report.md and figures/")
    ap.add_argument("--report", help="the report's path (default OUT/report.md)")
    ap.add_argument("--figures", help="the figures' folder (default OUT/figures)")
    ap.add_argument("--command", help="the command that made the study, shown in the report")
    ap.add_argument("--json", help="also write the claims as JSON here")
    args = ap.parse_args(argv)
    report_path = args.report or os.path.join(args.out, "report.md")
    try:
        data = load(args.db)
        fig_dir = args.figures or os.path.join(args.out, "figures")
        os.makedirs(os.path.dirname(os.path.abspath(report_path)), exist_ok=True)
        os.makedirs(fig_dir, exist_ok=True)
        plt.rcParams.update({"font.size": 8, "svg.hashsalt": "telos"})
        figures = []
        figures += plot_progress(data, fig_dir, "correct_confident_pct", ESTIMATORS,
                                 "% correct & confident", 6)
        figures += plot_progress(data, fig_dir, "log_loss", PROBABILISTIC, "log-loss (nats)", 7)
        figures += plot_log_loss_bars(data, fig_dir)
        figures += plot_own_beta(data, fig_dir)
        figures += plot_task(data, fig_dir)
        rows = write_report(data, report_path, fig_dir, figures,
                            args.command or data["info"].get("command"))
        if args.json:
            with open(args.json, "w") as f:
                json.dump(rows, f, indent=1, default=float)
    except ReportError as e:
        print(f"study_report.py: {e}", file=sys.stderr)
        return 2
    print(f"study_report.py: wrote {report_path} and "
          f"{len(figures)} figures")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
