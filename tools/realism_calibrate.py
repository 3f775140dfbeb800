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
--refine rounds of a local search around the best candidate, each halving the step. Prints the best parameters and writes every candidate's
score to OUT/calibration_<model>.csv.

The hesitation, letting-go and rim parameters (SHARED) are one set in the operator profile, so
they are fitted once, with the `correlated` model; the `submovement` fit searches only its own
parameters and holds the shared ones at the best row of --shared (a calibration_correlated.csv),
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


def arrival_gap(out):
    """Recorded share of arrived reaches minus the simulated share, at least 0."""
    a = pd.read_csv(os.path.join(out, "arrivals.csv")).set_index(["source", "participant"])
    return max(0.0, a.loc[("recorded", "all"), "share"] - a.loc[("simulated", "simulated"), "share"])


def fixed_shared(args):
    """The shared parameters the submovement fit holds: --shared's best row, or none (the
    profile's own)."""
    if args.model == "correlated" or args.shared is None:
        return {}
    rows = pd.read_csv(args.shared)
    best = rows.loc[rows["score"].idxmin()]
    return {k: float(best[k]) for k in SHARED}


def score(args, logs, goals, params, tag):
    """Mean KS, the excess over the spread between people, the arrival gap and their sum."""
    out = os.path.join(args.out, "runs", tag)
    cmd = [args.telos, "realism", "--goals", goals, *logs, "--scenario", args.scenario,
           "--trials", str(args.trials), "--out", out,
           "--set", "operator.profile=calibrated-gamepad", "--set", f"operator.model={args.model}"]
    for key, value in {**args.fixed, **params}.items():
        cmd += ["--set", f"operator.params.{key}={value:.4g}"]
    result = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"realism_calibrate.py: {result.stderr.strip()}")
    d = pd.read_csv(os.path.join(out, "distances.csv"))
    ks = float(d["ks"].mean())
    excess = float((d["ks"] - d["lopo_ks_max"]).clip(lower=0.0).sum())
    gap = arrival_gap(out)
    return {"mean_ks": ks, "lopo_excess": excess, "arrival_gap": gap,
            "score": ks + excess + gap}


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
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    args.fixed = fixed_shared(args)
    logs = sorted(glob.glob(os.path.join(args.data, "*", "log.csv")))
    if not logs:
        sys.exit(f"realism_calibrate.py: {args.data}: no */log.csv found")
    goals = os.path.join(os.path.dirname(logs[0]), "goals.yaml")
    box = BOXES[args.model]
    rng = np.random.default_rng(args.seed)
    rows = []
    for i in range(args.candidates):
        params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in box.items()}
        rows.append({**params, **score(args, logs, goals, params, f"{args.model}-{i}")})
    best = min(rows, key=lambda r: r["score"])
    step = 0.25
    for r in range(args.refine):
        for i in range(len(box)):
            params = {}
            for k, (lo, hi) in box.items():
                params[k] = float(np.clip(best[k] + step * (hi - lo) * rng.normal(), lo, hi))
            row = {**params, **score(args, logs, goals, params, f"{args.model}-r{r}-{i}")}
            rows.append(row)
            if row["score"] < best["score"]:
                best = row
        step /= 2
    os.makedirs(args.out, exist_ok=True)
    pd.DataFrame([{**args.fixed, **r} for r in rows]).to_csv(
        os.path.join(args.out, f"calibration_{args.model}.csv"), index=False)
    print(f"best score {best['score']:.3f} (mean KS {best['mean_ks']:.3f}, excess over the "
          f"spread {best['lopo_excess']:.3f}, arrival gap {best['arrival_gap']:.3f}) of "
          f"{len(rows)} evaluations:")
    for k in box:
        print(f"  {k}: {best[k]:.3g}")
    for k, v in args.fixed.items():
        print(f"  {k}: {v:.3g} (held)")


if __name__ == "__main__":
    main()
