"""The study's figures in the style of the paper's Figs. 6-10: rows group, columns interface,
means ± standard errors over subjects (each subject's mean over its trials), n in every panel,
significance stars from the claims' tests where the report has them."""
import math
import os
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
import telos_plot_style as style  # noqa: E402

from .claims import panels  # noqa: E402
from .loading import estimators_of  # noqa: E402

PROGRESS = list(range(10, 101, 10))
INTENT = [(0, "no change of intent", "no_change"), (1, "change of intent", "change")]


class Output:
    """Where and how figures are written."""

    def __init__(self, folder, fmt=style.DEFAULT_FORMAT, dpi=style.DEFAULT_DPI):
        self.folder, self.fmt, self.dpi = folder, fmt, dpi

    def save(self, fig, stem):
        return style.save_figure(plt, fig, self.folder, stem, self.fmt, self.dpi)


def layout(fig, top=0.86):
    """Fixed margins (tight_layout costs more than drawing the figure); `top` leaves room for
    a two-line title."""
    fig.subplots_adjust(left=0.09, right=0.98, top=top, bottom=0.12, wspace=0.22, hspace=0.5)


def grid(groups, interfaces, height=2.6):
    return plt.subplots(len(groups), len(interfaces), figsize=(3.6 * len(interfaces),
                        height * len(groups) + 0.4), squeeze=False, sharex=True)


def subject_count(trials):
    return trials.subject.nunique()


def panel_label(ax, group, interface, n):
    ax.set_title(f"{group}, {style.interface_title(interface)} (n = {n})", fontsize=9)


def per_subject_curve(trials, estimator, metric):
    ys = []
    for p in PROGRESS:
        col = f"{estimator}.{metric}_at_{p}"
        ys.append(style.mean_se(trials.groupby("subject")[col].mean().values)
                  if col in trials else (math.nan, math.nan))
    return ys


def plot_progress(data, out, metric, estimators, ylabel, fig_no):
    teleop = data["trials"][data["trials"].stage == "teleop"]
    groups, interfaces = panels(data["subjects"])
    names = []
    for coi, label, suffix in INTENT:
        fig, axes = grid(groups, interfaces)
        for r, g in enumerate(groups):
            for c, i in enumerate(interfaces):
                ax = axes[r][c]
                sub = teleop[(teleop.group == g) & (teleop.interface == i) & (teleop.coi == coi)]
                for k, e in enumerate(estimators):
                    ys = per_subject_curve(sub, e, metric)
                    # Dodged: the estimators' error bars side by side around each progress step.
                    xs = [p + style.dodge(k, len(estimators), 4.0) for p in PROGRESS]
                    ax.errorbar(xs, [y[0] for y in ys], yerr=style.error_bars([y[1] for y in ys]),
                                label=style.label(e), color=style.color(e, estimators),
                                marker=style.MARKERS.get(e, "o"), ms=3, lw=1.2, capsize=2)
                panel_label(ax, g, i, subject_count(sub))
                ax.grid(alpha=0.3)
                if c == 0:
                    ax.set_ylabel(ylabel, fontsize=8)
                if r == len(groups) - 1:
                    ax.set_xlabel("trajectory progress (%)", fontsize=8)
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"Fig. {fig_no}: {ylabel} vs progress, stage one, {label}\n"
                     "mean ± s.e. over n subjects (cumulative)", fontsize=9)
        layout(fig, top=0.82 if len(groups) > 1 else 0.72)
        names.append(out.save(fig, f"fig{fig_no}_{metric}_{suffix}"))
    return names


def plot_log_loss_bars(data, out, estimators):
    teleop = data["trials"][data["trials"].stage == "teleop"]
    groups, interfaces = panels(data["subjects"])
    fig, axes = grid(groups, interfaces)
    for r, g in enumerate(groups):
        for c, i in enumerate(interfaces):
            ax = axes[r][c]
            cell = teleop[(teleop.group == g) & (teleop.interface == i)]
            for k, e in enumerate(estimators):
                ms = []
                for coi, _, _ in INTENT:
                    sub = cell[cell.coi == coi]
                    ms.append(style.mean_se(sub.groupby("subject")[f"{e}.log_loss"].mean().values)
                              if f"{e}.log_loss" in sub else (math.nan, math.nan))
                x = np.arange(len(INTENT)) + style.dodge(k, len(estimators))
                ax.bar(x, [m[0] for m in ms], 0.8 / len(estimators),
                       yerr=style.error_bars([m[1] for m in ms]), label=style.label(e),
                       color=style.color(e, estimators), capsize=2)
            ax.set_xticks(range(len(INTENT)))
            ax.set_xticklabels([lab for _, lab, _ in INTENT], fontsize=8)
            panel_label(ax, g, i, subject_count(cell))
            if c == 0:
                ax.set_ylabel("mean log-loss (nats)", fontsize=8)
            ax.grid(axis="y", alpha=0.3)
    axes[0][0].legend(fontsize=7)
    fig.suptitle("Fig. 8: mean log-loss over whole trajectories, stage one\n"
                 "mean ± s.e. over n subjects", fontsize=9)
    layout(fig, top=0.82 if len(groups) > 1 else 0.72)
    return [out.save(fig, "fig8_mean_log_loss")]


def star_above(ax, x, top, p):
    mark = style.stars(p)
    if mark:
        ax.annotate(mark, (x, top), ha="center", va="bottom", fontsize=7)


def cell_p(rows, cid, cell):
    """The p of claim `cid` in `cell` (a dict of split keys), nan when not tested there."""
    for row in rows:
        if row["claim"].id != cid:
            continue
        for c in row["cells"]:
            if c["cell"] == cell:
                return c["result"]["p"]
    return math.nan


def plot_own_beta(data, out, own_other, rows):
    groups, interfaces = panels(data["subjects"])
    fig, axes = plt.subplots(1, 2, figsize=(8.0, 3.4))
    ax = axes[0]
    labels, x = [], 0
    for i in interfaces:
        for g in groups:
            sub = own_other[(own_other.interface == i) & (own_other.group == g)]
            if sub.empty:
                continue
            tops = []
            for k, (col, name, colour) in enumerate([
                    ("own", "own beta*", style.COLORS["rbii-2"]),
                    ("other", "other beta* (¬beta*)", style.COLORS["amnesic"])]):
                m, se = style.mean_se(sub[col].values)
                ax.bar(x + (k - 0.5) * 0.38, m, 0.38, yerr=style.error_bars([se])[0],
                       color=colour, capsize=2, label=name if x == 0 else None)
                tops.append(m + style.error_bars([se])[0])
            star_above(ax, x, max(tops), cell_p(rows, "C8", {"group": g, "interface": i}))
            labels.append(f"{g}\n{style.interface_title(i)}\nn = {len(sub)}")
            x += 1
    ax.set_xticks(range(len(labels)))
    ax.set_xticklabels(labels, fontsize=7)
    ax.set_ylabel("RBII-2 mean log-loss, stage one", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    ax.set_title("own beta* vs other subjects' beta* (C8 stars)", fontsize=9)
    ax = axes[1]
    s = data["subjects"]
    for k, i in enumerate(interfaces):
        for gi, (g, marker) in enumerate(zip(groups, ["o", "^", "s", "D"])):
            sub = s[(s.interface == i) & (s.grp == g)]
            jitter = np.linspace(-0.15, 0.15, len(sub)) if len(sub) > 1 else [0.0]
            ax.scatter(k + np.asarray(jitter), sub.beta_star, marker=marker, s=18,
                       label=f"{g}" if k == 0 else None,
                       color=style.COLORS["rbii-2"] if gi == 0 else style.EXTRA_COLORS[-1])
    ax.set_xticks(range(len(interfaces)))
    ax.set_xticklabels([f"{style.interface_title(i)}\nn = {(s.interface == i).sum()}"
                        for i in interfaces], fontsize=8)
    ax.set_ylabel("fitted beta* (1/rad)", fontsize=8)
    ax.legend(fontsize=7)
    ax.grid(axis="y", alpha=0.3)
    ax.set_title("beta* per subject", fontsize=9)
    fig.suptitle("Fig. 9: benefit of the subject's own rationality index (mean ± s.e. over n "
                 "subjects)", fontsize=9)
    fig.subplots_adjust(left=0.09, right=0.98, top=0.84, bottom=0.2, wspace=0.25)
    return [out.save(fig, "fig9_own_vs_other_beta")]


def plot_task(data, out, rows):
    trials = data["trials"]
    groups, interfaces = panels(data["subjects"])
    stages = ["teleop", "rbii-1", "rbii-2"]
    names = []
    for coi, label, suffix in INTENT:
        fig, axes = plt.subplots(2, len(interfaces), figsize=(3.6 * len(interfaces), 5.4),
                                 squeeze=False)
        for r, (metric, ylabel, cid) in enumerate([("task.time_s", "task time (s)", "C11"),
                                                   ("task.mode_switches", "mode switches",
                                                    "C12")]):
            for c, i in enumerate(interfaces):
                ax = axes[r][c]
                tops = np.zeros(len(groups))
                for k, st in enumerate(stages):
                    ms = []
                    for g in groups:
                        sub = trials[(trials.group == g) & (trials.interface == i) &
                                     (trials.coi == coi) & (trials.stage == st)]
                        ms.append(style.mean_se(sub.groupby("subject")[metric].mean().values))
                    x = np.arange(len(groups)) + style.dodge(k, len(stages))
                    bars = style.error_bars([m[1] for m in ms])
                    ax.bar(x, [m[0] for m in ms], 0.26, yerr=bars, color=style.color(st),
                           capsize=2, label=style.label(st))
                    tops = np.fmax(tops, np.asarray([m[0] for m in ms]) + np.asarray(bars))
                for gi, g in enumerate(groups):
                    star_above(ax, gi, tops[gi], cell_p(rows, cid, {"group": g, "interface": i,
                                                                  "coi": coi}))
                n = [trials[(trials.group == g) & (trials.interface == i)].subject.nunique()
                     for g in groups]
                ax.set_xticks(range(len(groups)))
                ax.set_xticklabels([f"{g}\nn = {k}" for g, k in zip(groups, n)], fontsize=8)
                ax.set_title(style.interface_title(i), fontsize=9)
                if c == 0:
                    ax.set_ylabel(ylabel, fontsize=8)
                ax.grid(axis="y", alpha=0.3)
        axes[0][0].legend(fontsize=7)
        fig.suptitle(f"Fig. 10: task time and mode switches, {label}\nmean ± s.e. over n "
                     "subjects; stars: teleoperation vs assistance (C11, C12)", fontsize=9)
        fig.subplots_adjust(left=0.09, right=0.98, top=0.86, bottom=0.1, wspace=0.22,
                            hspace=0.45)
        names.append(out.save(fig, f"fig10_task_{suffix}"))
    return names


def draw_all(data, out, rows, own_other):
    """Every figure; returns their file names in report order."""
    style.configure(plt)
    os.makedirs(out.folder, exist_ok=True)
    every = estimators_of(data["trials"])
    probabilistic = [e for e in every if e != "amnesic"]
    names = []
    names += plot_progress(data, out, "correct_confident_pct", every, "% correct & confident", 6)
    names += plot_progress(data, out, "log_loss", probabilistic, "log-loss (nats)", 7)
    names += plot_log_loss_bars(data, out, probabilistic)
    names += plot_own_beta(data, out, own_other, rows)
    names += plot_task(data, out, rows)
    return names
