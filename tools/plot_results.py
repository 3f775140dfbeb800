#!/usr/bin/python3
"""Plots of telos results, as PNG (default, 200 dpi), PDF or SVG files (docs/sweep.md, "Plots").

Input is either a set of per-trial summary.json files (from `telos run`) or a sweep database
(from `telos sweep`). Plots:

  progress     progress curves of % correct-confident and log-loss per estimator
               (paper Figs. 6 and 7): progress_correct_confident.png, progress_log_loss.png
  logloss      mean log-loss per estimator with standard error (Fig. 8): log_loss_bars.png
  task         task time and mode switches, teleoperation vs rbii-1 vs rbii-2 assistance
               (Fig. 10): task_bars.png
  heatmap      delta x beta heatmaps of rbii-2's mean log-loss and % correct-confident (a sweep
               database with inference.delta and inference.beta axes):
               heatmap_log_loss.png, heatmap_correct_confident.png

Colours, labels and the standard error are those of the study report (tools/telos_plot_style.py).
A database does not record its scenario: --scenario FILE names it, so that panels name the
interface and the task plot labels the assistance when neither is a swept axis.

Examples:
  tools/plot_results.py --json runs/ --out plots/ --format pdf
  tools/plot_results.py --db sweep.db --out plots/ --plot heatmap --where assistance.estimator=none
"""

import argparse
import json
import math
import os
import sqlite3
import sys

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import telos_plot_style as style  # noqa: E402

ESTIMATORS = style.ESTIMATORS
PROBABILISTIC = style.PROBABILISTIC
ASSISTANCE = ["none", "amnesic", "memory", "rbii-1", "rbii-2"]
ASSISTANCE_VALUES = set(ASSISTANCE)
INTERFACE_VALUES = {"joystick", "sip-n-puff"}
PROGRESS = list(range(10, 101, 10))


class InputError(Exception):
    """Bad input: printed on one line, exit status 2."""


class Trial:
    """One trial: its metrics, assistance mode, interface and (from a sweep) cell values."""

    def __init__(self, metrics, assistance=None, interface=None, cell=None):
        self.metrics = metrics
        self.assistance = assistance
        self.interface = interface
        self.cell = cell or {}


def load_json(paths):
    files = []
    for path in paths:
        if os.path.isdir(path):
            for root, _, names in sorted(os.walk(path)):
                files += [os.path.join(root, n) for n in sorted(names) if n.endswith(".json")]
        elif os.path.isfile(path):
            files.append(path)
        else:
            raise InputError(f"{path}: no such file or directory")
    trials = []
    for name in files:
        try:
            with open(name, encoding="utf-8") as f:
                doc = json.load(f)
        except (OSError, json.JSONDecodeError) as e:
            raise InputError(f"{name}: not a readable JSON summary: {e}") from e
        if not isinstance(doc, dict) or not isinstance(doc.get("metrics"), dict):
            raise InputError(f"{name}: expected an object with a \"metrics\" object")
        metrics = {k: float(v) for k, v in doc["metrics"].items()
                   if isinstance(v, (int, float)) and not isinstance(v, bool)}
        trials.append(Trial(metrics, doc.get("assistance"), doc.get("interface")))
    if not trials:
        raise InputError(f"{' '.join(paths)}: no summary JSON files found")
    return trials


def apply_scenario(trials, path):
    """Gives every trial without a swept interface or assistance the scenario file's own
    (`interface.type`, default joystick; `assistance.estimator`, default none)."""
    import yaml
    try:
        with open(path, encoding="utf-8") as f:
            doc = yaml.safe_load(f)
    except (OSError, yaml.YAMLError) as e:
        raise InputError(f"{path}: not a readable scenario file: {e}") from e
    if not isinstance(doc, dict):
        raise InputError(f"{path}: expected a scenario (a map)")
    interface = (doc.get("interface") or {}).get("type", "joystick")
    assistance = (doc.get("assistance") or {}).get("estimator", "none")
    if interface not in INTERFACE_VALUES:
        raise InputError(f"{path}: interface.type: expected joystick or sip-n-puff, got "
                         f"'{interface}'")
    for t in trials:
        t.interface = t.interface or interface
        t.assistance = t.assistance or assistance


def load_db(path, where):
    if not os.path.isfile(path):
        raise InputError(f"{path}: no such sweep database")
    try:
        con = sqlite3.connect(f"file:{path}?mode=ro", uri=True)
        axes = json.loads(con.execute("SELECT grid FROM sweep").fetchone()[0])
        cells = {}
        for cell, key, value in con.execute("SELECT cell, key, value FROM cells ORDER BY cell, axis"):
            cells.setdefault(cell, {})[key] = value
        metrics = {}
        for cell, trial, name, value in con.execute(
                "SELECT cell, trial, name, value FROM metrics ORDER BY cell, trial, position"):
            metrics.setdefault((cell, trial), {})[name] = math.nan if value is None else value
        keys = [tuple(r) for r in con.execute("SELECT cell, trial FROM trials ORDER BY cell, trial")]
        con.close()
    except (sqlite3.Error, TypeError, ValueError) as e:
        raise InputError(f"{path}: not a telos sweep database: {e}") from e
    # The assistance and interface axes are recognised by their values, whatever their key.
    assistance_key = next((a["key"] for a in axes if set(a["values"]) <= ASSISTANCE_VALUES), None)
    interface_key = next((a["key"] for a in axes if set(a["values"]) <= INTERFACE_VALUES), None)
    filters = []
    for w in where:
        key, sep, value = w.partition("=")
        if not sep or key not in [a["key"] for a in axes]:
            raise InputError(f"--where {w}: expected key=value with a swept key "
                             f"({', '.join(a['key'] for a in axes)})")
        filters.append((key, value))
    trials = []
    for key in keys:
        cell = cells.get(key[0], {})
        if all(_same_value(cell.get(k), v) for k, v in filters):
            trials.append(Trial(metrics.get(key, {}), cell.get(assistance_key),
                                cell.get(interface_key), cell))
    if not trials:
        raise InputError(f"{path}: no stored trials match")
    return trials


def _same_value(a, b):
    if a is None:
        return False
    try:
        return float(a) == float(b)
    except ValueError:
        return a == b


mean_se = style.mean_se


def interfaces(trials):
    found = sorted({t.interface for t in trials if t.interface}, key=str)
    return found or [None]


def by_interface(trials, interface):
    return [t for t in trials if interface is None or t.interface == interface]


def teleoperation(trials):
    """Figs. 6-8 are of teleoperation without assistance, when such trials are present."""
    unassisted = [t for t in trials if t.assistance in (None, "none")]
    return (unassisted, "teleoperation") if unassisted else (trials, "all trials")


def panel_title(interface):
    return style.interface_title(interface)


class Output:
    """Where and how figures are written (--out, --format, --dpi)."""

    def __init__(self, folder, fmt=style.DEFAULT_FORMAT, dpi=style.DEFAULT_DPI):
        self.folder, self.fmt, self.dpi = folder, fmt, dpi


def save(fig, out, stem):
    name = style.save_figure(plt, fig, out.folder, stem, out.fmt, out.dpi)
    path = os.path.join(out.folder, name)
    print(path)
    return path


def estimator_label(e):
    return style.label(e)


def plot_progress(trials, out, metric, estimators, ylabel, title, stem):
    trials, which = teleoperation(trials)
    panels = interfaces(trials)
    fig, axes = plt.subplots(1, len(panels), figsize=(5.5 * len(panels), 4.4), squeeze=False)
    drawn = False
    for ax, interface in zip(axes[0], panels):
        group = by_interface(trials, interface)
        shown = [e for e in estimators
                 if any(f"{e}.{metric}_at_10" in t.metrics for t in group)]
        for k, e in enumerate(shown):
            points = [mean_se([t.metrics.get(f"{e}.{metric}_at_{p}") for t in group])
                      for p in PROGRESS]
            # Dodged: each estimator's error bars a little to the side of the progress step.
            xs = [p + style.dodge(k, len(shown), 4.0) for p in PROGRESS]
            ax.errorbar(xs, [m for m, _ in points], yerr=style.error_bars([s for _, s in points]),
                        marker=style.MARKERS.get(e, "o"), capsize=3, color=style.color(e, shown),
                        label=estimator_label(e))
            drawn = True
        ax.set_xlabel("trajectory progress (%)")
        ax.set_ylabel(ylabel)
        ax.set_xticks(PROGRESS)
        ax.set_title(f"{panel_title(interface)} (n = {len(group)} trials)")
        ax.grid(alpha=0.3)
        ax.legend(title="estimator")
    if not drawn:
        plt.close(fig)
        raise InputError(f"no '<estimator>.{metric}_at_10' … '_at_100' metrics in the input")
    # Two lines and room above the axes: one narrow panel cannot hold the title on one line.
    fig.suptitle(f"{title}\n({which}, mean ± s.e. over n trials, cumulative)")
    fig.tight_layout(rect=(0, 0, 1, 0.9))
    return save(fig, out, stem)


def plot_log_loss_bars(trials, out):
    trials, which = teleoperation(trials)
    panels = interfaces(trials)
    fig, ax = plt.subplots(figsize=(6.5, 4.4))
    drawn = False
    for i, e in enumerate(PROBABILISTIC):
        stats = [mean_se([t.metrics.get(f"{e}.log_loss") for t in by_interface(trials, p)])
                 for p in panels]
        if all(math.isnan(m) for m, _ in stats):
            continue
        xs = [k + style.dodge(i, len(PROBABILISTIC)) for k in range(len(panels))]
        ax.bar(xs, [m for m, _ in stats], 0.8 / len(PROBABILISTIC),
               yerr=style.error_bars([s for _, s in stats]), capsize=4, color=style.color(e),
               label=estimator_label(e))
        drawn = True
    if not drawn:
        plt.close(fig)
        raise InputError("no '<estimator>.log_loss' metrics in the input")
    ax.set_xticks(range(len(panels)))
    ax.set_xticklabels([f"{panel_title(p)}\nn = {len(by_interface(trials, p))} trials"
                        for p in panels])
    ax.set_xlabel("control interface")
    ax.set_ylabel("mean log-loss (lower is better)")
    ax.set_title(f"Mean log-loss per estimator\n({which}, mean ± s.e. over n trials)")
    ax.legend(title="estimator")
    ax.grid(axis="y", alpha=0.3)
    fig.tight_layout()
    return save(fig, out, "log_loss_bars")


def plot_task_bars(trials, out):
    # A trial without a recorded assistance (a database whose scenario is not known) is shown
    # as the scenario's own, rather than leaving the plot out.
    modes = [a for a in ASSISTANCE if any(t.assistance == a for t in trials)]
    if any(t.assistance is None for t in trials):
        modes.append(None)
    panels = interfaces(trials)
    fig, axes = plt.subplots(1, 2, figsize=(11, 4.4))
    for ax, metric, label in ((axes[0], "task.time_s", "task completion time (s)"),
                              (axes[1], "task.mode_switches", "mode switches")):
        for i, a in enumerate(modes):
            stats = [mean_se([t.metrics.get(metric) for t in by_interface(trials, p)
                              if t.assistance == a]) for p in panels]
            xs = [k + style.dodge(i, len(modes)) for k in range(len(panels))]
            ax.bar(xs, [m for m, _ in stats], 0.8 / len(modes),
                   yerr=style.error_bars([s for _, s in stats]), capsize=4,
                   color=style.color(a or "none"),
                   label=style.label(a) if a else "the scenario's assistance")
        ax.set_xticks(range(len(panels)))
        ax.set_xticklabels([f"{panel_title(p)}\nn = {len(by_interface(trials, p))} trials"
                            for p in panels])
        ax.set_xlabel("control interface")
        ax.set_ylabel(label)
        ax.set_title(label.capitalize() + " (mean ± s.e. over n trials)")
        ax.legend(title="assistance")
        ax.grid(axis="y", alpha=0.3)
    fig.suptitle("Teleoperation vs shared autonomy")
    fig.tight_layout()
    return save(fig, out, "task_bars")


def plot_heatmaps(trials, out):
    if not any("inference.delta" in t.cell and "inference.beta" in t.cell for t in trials):
        raise InputError("heatmaps need a sweep database with inference.delta and "
                         "inference.beta axes (--db)")
    deltas = sorted({float(t.cell["inference.delta"]) for t in trials})
    betas = sorted({float(t.cell["inference.beta"]) for t in trials})
    paths = []
    for metric, label, stem, cmap in (
            ("rbii-2.log_loss", "mean log-loss", "heatmap_log_loss", "viridis_r"),
            ("rbii-2.correct_confident_pct", "mean % correct-confident",
             "heatmap_correct_confident", "viridis")):
        grid = [[math.nan] * len(deltas) for _ in betas]
        counts = set()
        for i, b in enumerate(betas):
            for j, d in enumerate(deltas):
                cell = [t.metrics.get(metric) for t in trials
                        if float(t.cell["inference.delta"]) == d
                        and float(t.cell["inference.beta"]) == b]
                counts.add(len(cell))
                grid[i][j] = mean_se(cell)[0]
        fig, ax = plt.subplots(figsize=(6.5, 5))
        image = ax.imshow(grid, origin="lower", aspect="auto", cmap=cmap)
        ax.set_xticks(range(len(deltas)))
        ax.set_xticklabels([f"{d:g}" for d in deltas], rotation=45)
        ax.set_yticks(range(len(betas)))
        ax.set_yticklabels([f"{b:g}" for b in betas])
        ax.set_xlabel("Δ (change-of-intent probability per inference step)")
        ax.set_ylabel("β (rationality index)")
        n = "–".join(str(c) for c in sorted(counts))
        ax.set_title(f"RBII-2 {label} over Δ × β\n(mean of n = {n} trials per cell)")
        if len(deltas) * len(betas) <= 144:  # small grids: print each cell's value
            for i in range(len(betas)):
                for j in range(len(deltas)):
                    if math.isfinite(grid[i][j]):
                        # Dark text on light cells, white on dark ones.
                        colour = style.text_color(image.cmap(image.norm(grid[i][j])))
                        ax.text(j, i, f"{grid[i][j]:.3g}", ha="center", va="center",
                                fontsize=8, color=colour)
        fig.colorbar(image, ax=ax, label=label)
        fig.tight_layout()
        paths.append(save(fig, out, stem))
    return paths


PLOTS = {
    "progress": lambda trials, out: [
        plot_progress(trials, out, "correct_confident_pct", ESTIMATORS, "% correct & confident",
                      "Correct-confident predictions as the trajectory progresses",
                      "progress_correct_confident"),
        plot_progress(trials, out, "log_loss", PROBABILISTIC, "log-loss",
                      "Log-loss as the trajectory progresses", "progress_log_loss")],
    "logloss": plot_log_loss_bars,
    "task": plot_task_bars,
    "heatmap": plot_heatmaps,
}


def main(argv):
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    source = parser.add_mutually_exclusive_group(required=True)
    source.add_argument("--db", help="a sweep database (telos sweep --db)")
    source.add_argument("--json", nargs="+", metavar="PATH",
                        help="summary.json files or folders holding them")
    parser.add_argument("--out", required=True, help="folder for the figure files (created)")
    parser.add_argument("--scenario", metavar="FILE",
                        help="with --db: the swept scenario file, for the interface and "
                        "assistance when they are not swept axes")
    parser.add_argument("--plot", action="append", choices=sorted(PLOTS),
                        help="plot to draw (repeatable; default: every plot the input allows)")
    parser.add_argument("--where", action="append", default=[], metavar="KEY=VALUE",
                        help="with --db: only cells with this swept value (repeatable)")
    style.add_output_arguments(parser)
    args = parser.parse_args(argv)
    try:
        if args.where and not args.db:
            raise InputError("--where needs --db")
        if args.scenario and not args.db:
            raise InputError("--scenario needs --db (a summary names its own scenario)")
        trials = load_db(args.db, args.where) if args.db else load_json(args.json)
        if args.scenario:
            apply_scenario(trials, args.scenario)
        elif any(t.interface is None or t.assistance is None for t in trials):
            print("plot_results.py: note: the interface or the assistance is not a swept axis "
                  "and a database does not record its scenario; --scenario FILE names them",
                  file=sys.stderr)
        os.makedirs(args.out, exist_ok=True)
        style.configure(plt)
        plt.rcParams.update({"font.size": 10})
        out = Output(args.out, args.format, args.dpi)
        chosen = args.plot or sorted(PLOTS)
        drawn = 0
        for name in chosen:
            try:
                PLOTS[name](trials, out)
                drawn += 1
            except InputError as e:
                if args.plot:
                    raise
                print(f"plot_results.py: skipping {name}: {e}", file=sys.stderr)
        if drawn == 0:
            raise InputError("nothing to plot from this input")
    except InputError as e:
        print(f"plot_results.py: {e}", file=sys.stderr)
        return 2
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
