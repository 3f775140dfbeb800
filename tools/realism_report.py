#!/usr/bin/python3
"""The realism report of docs/realism.md: recorded gamepad teleoperation against simulated
operators, as a Markdown table and side-by-side PNG plots.

For each operator (the `boltzmann` operator and the calibrated `submovement` and `correlated`
models) it runs `telos realism` on every `*/log.csv` under DATA (goal file: the first folder's
goals.yaml) against scenarios/realism/cr5-layout.yaml, then writes into OUT:

  realism_table.md              KS distance recorded vs simulated per statistic and operator,
                                with the leave-one-participant-out spread between people, and
                                the share of reaches that arrived at their goal
  realism_<statistic>.png       the recorded distribution next to each simulated one
  realism_angle_progress.png    the goal angle along the path
The command's own CSVs (samples of the recorded data among them) go to a temporary folder, or to
--work: nothing derived row by row from the recordings is written into OUT.

Example:
  tools/realism_report.py /path/to/cr5-dev --out docs/realism
"""

import argparse
import glob
import os
import subprocess
import sys
import tempfile

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import pandas as pd  # noqa: E402

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import telos_plot_style as style  # noqa: E402

OPERATORS = [
    ("boltzmann", ["operator.profile=novice", "operator.model=boltzmann"]),
    ("submovement", ["operator.profile=calibrated-gamepad", "operator.model=submovement"]),
    ("correlated", ["operator.profile=calibrated-gamepad", "operator.model=correlated"]),
]
UNITS = {"speed": "m/s", "goal_angle": "rad", "idle_fraction": "", "idle_bout": "s",
         "error_correlation_time": "s", "path_ratio": "", "time_per_distance": "s/m",
         "velocity_peaks": ""}


def run_operator(args, name, sets, logs, goals):
    out = os.path.join(args.work, name)
    cmd = [args.telos, "realism", "--goals", goals, *logs, "--scenario", args.scenario,
           "--trials", str(args.trials), "--seed", str(args.seed), "--out", out]
    for s in sets:
        cmd += ["--set", s]
    result = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"realism_report.py: {name}: {result.stderr.strip()}")
    for line in result.stdout.strip().splitlines()[-2:]:
        print(f"{name}: {line}")
    return out


def table(runs):
    """KS per operator; a calibrated model's cell is marked * where it beats `boltzmann` and is
    within the largest leave-one-participant-out KS."""
    dist = {n: pd.read_csv(os.path.join(d, "distances.csv")).set_index("statistic")
            for n, d in runs}
    base = dist[runs[0][0]]
    lines = ["| statistic | " + " | ".join(f"KS {n}" for n, _ in runs) +
             " | LOPO KS mean | LOPO KS max |", "|" + "---|" * (len(runs) + 3)]
    for stat in base.index:
        lopo_max = base.loc[stat, "lopo_ks_max"]
        cells = []
        for n, _ in runs:
            ks = dist[n].loc[stat, "ks"]
            good = n != "boltzmann" and ks < dist["boltzmann"].loc[stat, "ks"] and ks <= lopo_max
            cells.append(f"{ks:.3f}{' *' if good else ''}")
        lines.append(f"| {stat} | {' | '.join(cells)} | {base.loc[stat, 'lopo_ks_mean']:.3f} | "
                     f"{lopo_max:.3f} |")
    return "\n".join(lines) + "\n\n" + arrivals_table(runs)


def arrivals_table(runs):
    """The share of reaches that arrived at their goal: recorded, and per simulated operator
    (trials that reached their goal within the layout's time limit)."""
    shares = {}
    for n, d in runs:
        a = pd.read_csv(os.path.join(d, "arrivals.csv")).set_index(["source", "participant"])
        shares[n] = a.loc[("simulated", "simulated")]
        recorded = a.loc[("recorded", "all")]
    cells = [f"{int(s['arrived'])} of {int(s['reaches'])} ({100 * s['share']:.0f} %)"
             for s in shares.values()]
    return ("| arrived at the goal | recorded | " + " | ".join(shares) + " |\n" +
            "|" + "---|" * (len(shares) + 2) + "\n" +
            f"| reaches | {int(recorded['arrived'])} of {int(recorded['reaches'])} "
            f"({100 * recorded['share']:.0f} %) | " + " | ".join(cells) + " |\n")


def plot_statistics(runs, out, dpi):
    samples = {n: pd.read_csv(os.path.join(d, "samples.csv")) for n, d in runs}
    recorded = samples[runs[0][0]]
    recorded = recorded[recorded["source"] == "recorded"]
    for stat in recorded["statistic"].unique():
        fig, axes = plt.subplots(1, len(runs) + 1, figsize=(3.2 * (len(runs) + 1), 2.8),
                                 sharex=True, sharey=True)
        rec = recorded[recorded["statistic"] == stat]["value"]
        hi = rec.quantile(0.99) if len(rec) else 1.0
        panels = [("recorded", rec)] + [
            (n, s[(s["source"] == "simulated") & (s["statistic"] == stat)]["value"])
            for n, s in samples.items()]
        for i, (ax, (name, values)) in enumerate(zip(axes, panels)):
            ax.hist(values.clip(upper=hi * 1.5), bins=30, density=True,
                    color=style.EXTRA_COLORS[i % len(style.EXTRA_COLORS)])
            ax.set_title(f"{name} (n={len(values)})", fontsize=9)
            ax.set_xlabel(f"{stat} [{UNITS.get(stat, '')}]" if UNITS.get(stat) else stat)
        axes[0].set_ylabel("density")
        fig.tight_layout()
        fig.savefig(os.path.join(out, f"realism_{stat}.png"), dpi=dpi)
        plt.close(fig)


def plot_progress(runs, out, dpi):
    fig, ax = plt.subplots(figsize=(5, 3.2))
    first = pd.read_csv(os.path.join(runs[0][1], "angle_progress.csv"))
    rec = first[first["source"] == "recorded"]
    ax.plot(rec["bin_low"] + 0.05, rec["mean_angle"], "k-o", label="recorded")
    for i, (name, d) in enumerate(runs):
        p = pd.read_csv(os.path.join(d, "angle_progress.csv"))
        p = p[(p["source"] == "simulated") & (p["n"] > 0)]
        ax.plot(p["bin_low"] + 0.05, p["mean_angle"], "-", marker=".",
                color=style.EXTRA_COLORS[i % len(style.EXTRA_COLORS)], label=name)
    ax.set_xlabel("fraction of the distance to the goal covered")
    ax.set_ylabel("mean angle to the goal [rad]")
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(os.path.join(out, "realism_angle_progress.png"), dpi=dpi)
    plt.close(fig)


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data", help="folder of <participant>_rNN/log.csv recordings")
    parser.add_argument("--telos", default="build/default/tools/telos")
    parser.add_argument("--scenario", default="scenarios/realism/cr5-layout.yaml")
    parser.add_argument("--trials", type=int, default=100)
    parser.add_argument("--seed", type=int, default=1)
    parser.add_argument("--dpi", type=style.positive_dpi, default=style.DEFAULT_DPI)
    parser.add_argument("--out", required=True)
    parser.add_argument("--work", help="folder for the command's CSVs (default: a temporary one)")
    args = parser.parse_args()
    if args.work is None:
        args.work = tempfile.mkdtemp(prefix="realism-")
    logs = sorted(glob.glob(os.path.join(args.data, "*", "log.csv")))
    if not logs:
        sys.exit(f"realism_report.py: {args.data}: no */log.csv found")
    goals = os.path.join(os.path.dirname(logs[0]), "goals.yaml")
    os.makedirs(args.out, exist_ok=True)
    runs = [(name, run_operator(args, name, sets, logs, goals)) for name, sets in OPERATORS]
    with open(os.path.join(args.out, "realism_table.md"), "w", encoding="utf-8") as f:
        f.write(table(runs))
    plot_statistics(runs, args.out, args.dpi)
    plot_progress(runs, args.out, args.dpi)
    print(table(runs))


if __name__ == "__main__":
    main()
