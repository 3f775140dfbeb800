#!/usr/bin/python3
"""Calibrates an operator model to recorded teleoperation (docs/realism.md, Calibration).

Seeded simulation-based optimisation on the realism distances: a random search over the model's
parameter box (numpy Generator seeded with --seed), each candidate scored by `telos realism`
(--trials simulated reaches of scenarios/realism/cr5-layout.yaml, seeds 1 … trials) as the mean
Kolmogorov–Smirnov distance over every statistic; then --refine rounds of a local search around
the best candidate, each halving the step. Prints the best parameters and writes every
candidate's score to OUT/calibration_<model>.csv.

Example:
  tools/realism_calibrate.py /path/to/cr5-dev --model submovement --out /tmp/calibration
"""

import argparse
import glob
import os
import subprocess
import sys

import numpy as np
import pandas as pd

# The search box per model: parameter -> (low, high).
BOXES = {
    "submovement": {
        "primary_fraction": (0.5, 1.0),
        "submovement_base_s": (0.2, 1.5),
        "submovement_per_bit_s": (0.0, 0.6),
        "submovement_gap_s": (0.1, 1.0),
        "aim_noise_fraction": (0.0, 0.4),
        "idle_rate_per_s": (0.0, 1.5),
        "idle_median_s": (0.2, 4.0),
        "release_angle_rad": (0.0, 1.0),
        "rim_push": (0.0, 1.0),
        "rim_gain": (1.0, 1.25),
    },
    "correlated": {
        "correlation_time_s": (0.1, 2.0),
        "direction_error_sd_rad": (0.05, 0.8),
        "magnitude_noise_sd": (0.0, 0.5),
        "gain_per_s": (0.5, 4.0),
        "idle_rate_per_s": (0.0, 1.5),
        "idle_median_s": (0.2, 4.0),
        "release_angle_rad": (0.0, 1.0),
        "rim_push": (0.0, 1.0),
        "rim_gain": (1.0, 1.25),
    },
}


def score(args, logs, goals, params, tag):
    out = os.path.join(args.out, "runs", tag)
    cmd = [args.telos, "realism", "--goals", goals, *logs, "--scenario", args.scenario,
           "--trials", str(args.trials), "--out", out,
           "--set", "operator.profile=calibrated-gamepad", "--set", f"operator.model={args.model}"]
    for key, value in params.items():
        cmd += ["--set", f"operator.params.{key}={value:.4g}"]
    result = subprocess.run(cmd, capture_output=True, text=True, check=False)
    if result.returncode != 0:
        sys.exit(f"realism_calibrate.py: {result.stderr.strip()}")
    return float(pd.read_csv(os.path.join(out, "distances.csv"))["ks"].mean())


def main():
    parser = argparse.ArgumentParser(description=__doc__,
                                     formatter_class=argparse.RawDescriptionHelpFormatter)
    parser.add_argument("data")
    parser.add_argument("--model", choices=sorted(BOXES), required=True)
    parser.add_argument("--telos", default="build/default/tools/telos")
    parser.add_argument("--scenario", default="scenarios/realism/cr5-layout.yaml")
    parser.add_argument("--candidates", type=int, default=60)
    parser.add_argument("--refine", type=int, default=3)
    parser.add_argument("--trials", type=int, default=30)
    parser.add_argument("--seed", type=int, default=7)
    parser.add_argument("--out", required=True)
    args = parser.parse_args()
    logs = sorted(glob.glob(os.path.join(args.data, "*", "log.csv")))
    if not logs:
        sys.exit(f"realism_calibrate.py: {args.data}: no */log.csv found")
    goals = os.path.join(os.path.dirname(logs[0]), "goals.yaml")
    box = BOXES[args.model]
    rng = np.random.default_rng(args.seed)
    rows = []
    for i in range(args.candidates):
        params = {k: float(rng.uniform(lo, hi)) for k, (lo, hi) in box.items()}
        rows.append({**params, "score": score(args, logs, goals, params, f"{args.model}-{i}")})
    best = min(rows, key=lambda r: r["score"])
    step = 0.25
    for r in range(args.refine):
        for i in range(len(box)):
            params = {}
            for k, (lo, hi) in box.items():
                params[k] = float(np.clip(best[k] + step * (hi - lo) * rng.normal(), lo, hi))
            row = {**params, "score": score(args, logs, goals, params,
                                            f"{args.model}-r{r}-{i}")}
            rows.append(row)
            if row["score"] < best["score"]:
                best = row
        step /= 2
    os.makedirs(args.out, exist_ok=True)
    pd.DataFrame(rows).to_csv(os.path.join(args.out, f"calibration_{args.model}.csv"),
                              index=False)
    print(f"best mean KS {best['score']:.3f}:")
    for k in box:
        print(f"  {k}: {best[k]:.3g}")


if __name__ == "__main__":
    main()
