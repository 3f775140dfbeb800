#!/usr/bin/python3
"""Calibrates an operator model to recorded teleoperation (docs/realism.md, Calibration).

Seeded simulation-based optimisation on the realism distances: a random search over the model's
parameter box (numpy Generator seeded with --seed), each candidate scored by `telos realism`
(--trials simulated reaches of scenarios/realism/cr5-layout.yaml, seeds 1 … trials) as the mean
Kolmogorov–Smirnov distance over every statistic, plus the sum over statistics of how far KS
exceeds the largest leave-one-participant-out KS (0 within the spread between people), plus the
arrival gap: the share of recorded reaches that arrived at their goal minus the share of
simulated ones that did (0 when the simulated operator arrives at least as often), so an
operator that never gets there cannot win on the statistics of its unfinished reaches; then
--refine rounds of a local search around the best candidate, each halving the step; last, the
--finalists best candidates are scored again on --final-trials reaches (seeds 1 … final-trials)
and the fit is the best of those whose simulated reaches arrive as the recorded ones do (a
share at least the one-sided 95 % Clopper–Pearson lower bound of the recorded share: 0.942 for
50 of 50), or the best of all finalists when none does; so a candidate that was lucky on the
first seeds (arriving every time on 30 reaches, say) does not win. Prints the fit and writes every candidate's scores
to OUT/calibration_<model>.csv (`final_score` and `final_arrived` for the finalists, `fit` 1
on the fit's row); --from such a file skips the
search and scores its finalists again.

The hesitation, letting-go and rim parameters (SHARED) are one set in the operator profile, so
they are fitted once, with the `correlated` model; the `submovement` fit searches only its own
parameters and holds the shared ones at the fit of --shared (a calibration_correlated.csv),
or at the calibrated-gamepad profile's values without it.

Example:
  tools/realism_calibrate.py /path/to/cr5-dev --model correlated --out /tmp/calibration
  tools/realism_calibrate.py /path/to/cr5-dev --model submovement --out /tmp/calibration \
      --shared /tmp/calibration/calibration_correlated.csv
"""

import argparse
import glob
import os
import subprocess
import sys

import numpy as np
import pandas as pd
from scipy import stats

# The hesitation, letting-go and rim parameters, one set in the profile: parameter -> box.
SHARED = {
    "idle_rate_per_s": (0.0, 1.5),
    "idle_median_s": (0.2, 4.0),
    "release_angle_rad": (0.0, 1.0),
    "rim_push": (0.0, 1.0),
    "rim_gain": (1.0, 1.25),
}
# The search box per model: parameter -> (low, high).
BOXES = {
    "submovement": {
        "primary_fraction": (0.3, 1.0),
        "submovement_base_s": (0.2, 1.5),
        "submovement_per_bit_s": (0.0, 0.6),
        "submovement_gap_s": (0.1, 1.5),
        "aim_noise_fraction": (0.0, 0.6),
    },
    "correlated": {
        "correlation_time_s": (0.1, 5.0),
        "direction_error_sd_rad": (0.05, 0.8),
        "magnitude_noise_sd": (0.0, 0.5),
        "gain_per_s": (0.2, 4.0),
        **SHARED,
    },
}


def arrivals(out):
    """(recorded reaches, recorded arrived, simulated share arrived) of a realism run."""
    a = pd.read_csv(os.path.join(out, "arrivals.csv")).set_index(["source", "participant"])
    rec = a.loc[("recorded", "all")]
    return int(rec["reaches"]), int(rec["arrived"]), float(a.loc[("simulated", "simulated"),
                                                                   "share"])


def fixed_shared(args):
    """The shared parameters the submovement fit holds: --shared's best row, or none (the
    profile's own)."""
    if args.model == "correlated" or args.shared is None:
        return {}
    rows = pd.read_csv(args.shared)
    best = rows.loc[rows["fit"] == 1].iloc[0]
    return {k: float(best[k]) for k in SHARED}


def score(args, logs, goals, params, tag, trials):
    """Mean KS, the excess over the spread between people, the arrival gap and their sum."""
    out = os.path.join(args.out, "runs", tag)
    cmd = [args.telos, "realism", "--goals", goals, *logs, "--scenario", args.scenario,
           "--trials", str(trials), "--out", out,
           "--set", "operator.profile=calibrated-gamepad", "--set", f"operator.model={args.model}"]
    for key, value in {**args.fixed, **params}.items():
        cmd += ["--set", f"operator.params.{key}={value:.4g}"]
    result = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"realism_calibrate.py: {result.stderr.strip()}")
    d = pd.read_csv(os.path.join(out, "distances.csv"))
    ks = float(d["ks"].mean())
    excess = float((d["ks"] - d["lopo_ks_max"]).clip(lower=0.0).sum())
    n, k, simulated = arrivals(out)
    gap = max(0.0, k / n - simulated)
    return {"mean_ks": ks, "lopo_excess": excess, "arrival_gap": gap,
            "score": ks + excess + gap, "arrived": simulated,
            "arrival_bound": float(stats.beta.ppf(0.05, k, n - k + 1)) if k > 0 else 0.0}


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data")
    parser.add_argument("--model", choices=sorted(BOXES), required=True)
    parser.add_argument("--telos", default="build/default/tools/telos")
    parser.add_argument("--scenario", default="scenarios/realism/cr5-layout.yaml")
    parser.add_argument("--candidates", type=int, default=100)
    parser.add_argument("--refine", type=int, default=4)
    parser.add_argument("--trials", type=int, default=30)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--shared", help="calibration_correlated.csv whose best row's shared "
                        "parameters the submovement fit holds (default: the profile's)")
    parser.add_argument("--finalists", type=int, default=5)
    parser.add_argument("--final-trials", type=int, default=100)
    parser.add_argument("--from", help="a calibration_<model>.csv: skip the search, score its "
                        "finalists again")
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    args.fixed = fixed_shared(args)
    logs = sorted(glob.glob(os.path.join(args.data, "*", "log.csv")))
    if not logs:
        sys.exit(f"realism_calibrate.py: {args.data}: no */log.csv found")
    goals = os.path.join(os.path.dirname(logs[0]), "goals.yaml")
    box = BOXES[args.model]
    source = getattr(args, "from")
    rows = (search(args, logs, goals, box) if source is None else
            pd.read_csv(source).drop(columns=["final_score", "final_arrived", "fit"],
                                     errors="ignore").to_dict("records"))
    best = finalists(args, logs, goals, box, rows)
    os.makedirs(args.out, exist_ok=True)
    pd.DataFrame([{**args.fixed, **r} for r in rows]).to_csv(
        os.path.join(args.out, f"calibration_{args.model}.csv"), index=False)
    print(f"fit: score {best['final_score']:.3f} on {args.final_trials} reaches, "
          f"{100 * best['final_arrived']:.0f} % arrived (on "
          f"{args.trials}: {best['score']:.3f}, mean KS {best['mean_ks']:.3f}), "
          f"{len(rows)} candidates:")
    for k in box:
        print(f"  {k}: {best[k]:.3g}")
    for k, v in args.fixed.items():
        print(f"  {k}: {v:.3g} (held)")


def search(args, logs, goals, box):
    """The random search and its local refinement: one row per candidate."""
    rng = np.random.default_rng(args.seed)
    rows = []
    for i in range(args.candidates):
        params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in box.items()}
        rows.append({**params, **score(args, logs, goals, params, f"{args.model}-{i}",
                                       args.trials)})
    best = min(rows, key=lambda r: r["score"])
    step = 0.25
    for r in range(args.refine):
        for i in range(len(box)):
            params = {}
            for k, (lo, hi) in box.items():
                params[k] = float(np.clip(best[k] + step * (hi - lo) * rng.normal(), lo, hi))
            row = {**params, **score(args, logs, goals, params, f"{args.model}-r{r}-{i}",
                                     args.trials)}
            rows.append(row)
            if row["score"] < best["score"]:
                best = row
        step /= 2
    return rows


def finalists(args, logs, goals, box, rows):
    """Scores the --finalists best rows again on --final-trials reaches (their `final_score`)
    and returns the best of them."""
    order = sorted(range(len(rows)), key=lambda i: rows[i]["score"])[:args.finalists]
    arriving = []
    for rank, i in enumerate(order):
        params = {k: rows[i][k] for k in box}
        final = score(args, logs, goals, params, f"{args.model}-final-{rank}", args.final_trials)
        rows[i]["final_score"] = final["score"]
        rows[i]["final_arrived"] = final["arrived"]
        if final["arrived"] >= final["arrival_bound"]:
            arriving.append(i)
    best = min(arriving or order, key=lambda i: rows[i]["final_score"])
    rows[best]["fit"] = 1
    return rows[best]


if __name__ == "__main__":
    main()
