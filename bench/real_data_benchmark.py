#!/usr/bin/python3
"""Intent inference on recorded teleoperation: fit on each participant's first rounds, evaluate
on the rest, for every estimator and parametrisation, next to the recorded system's beliefs.

Usage: bench/real_data_benchmark.py DATA_DIR [--telos BUILD/tools/telos] [--train 1-5]
       [--test 6-10] [--seed 1]

DATA_DIR holds one folder per round, named <participant>_rNN, each with goals.yaml, log.csv
(t,x,y,z,vx,vy,vz,goal) and optionally peer.csv (t,estimator,map,confidence,p_<goal>...: the
beliefs of the system that assisted during the recording, one row per log row). For each
participant the parameters are fitted on the training rounds only; every number in the table
is the mean over all test rounds of all participants of that round's metric (as in
docs/model.md: % correct-confident and % incorrect-confident with δ1 = 0.3, log-loss
−mean log max(p_true, 1e-15)). Prints Markdown: the test-round table, the fitted values and
their flags, the training rounds' grids from which the settings for everybody are chosen, a
diagnosis of the training rounds (where the belief is right, wrong or unsure), a lapse
(ε-contaminated) likelihood's grid on the training rounds by a replay of RBII-2 that is checked
against `telos infer` on every round it uses, and an oracle analysis of the progress family on
the test rounds (points chosen with the test labels: the ceiling of the family, not a result).
"""
import argparse
import csv
import json
import math
import os
import re
import subprocess
import sys
import tempfile

DELTA1 = 0.3
FIT_SMALL = "beta,switch_rate_hz"
FIT_LARGE = "beta,switch_rate_hz,kappa,window_s"
FIT_IDLE = "beta,switch_rate_hz,kappa,window_s,idle_action_weight,idle_switch_scale"
# rbii-2-adaptive's own parameters, fitted on its own log-loss (it estimates β online).
FIT_ADAPTIVE = "switch_rate_hz,kappa,window_s,beta_grid_max"
FIT_MEMORY = "memory_cost_scale"
# Idle rows as no evidence and no time for a change of goal (docs/model.md, § Idle rows).
IDLE_OFF = ["--set", "inference.idle_action_weight=0", "--set", "inference.idle_switch_scale=0"]
# rbii-2-adaptive without any fit: one setting for everybody, chosen by the mean log-loss on the
# training rounds of all participants (docs/real-data.md), never on the test rounds.
ADAPTIVE_SETTING = IDLE_OFF + ["--set", "inference.switch_rate_hz=1", "--set", "inference.kappa=0",
                               "--set", "inference.window_s=0.1"]
# RBII-2 on progress alone (docs/model.md, § Progress): β = κ = 0, idle rows no evidence and no
# time for a change of goal; the fit or the grid below chooses β_p and the switch rate h.
PROGRESS_BASE = IDLE_OFF + ["--set", "inference.beta=0", "--set", "inference.kappa=0"]
FIT_PROGRESS = "progress_beta,switch_rate_hz"
# The recorded system's own likelihood in RBII form: progress at 0.1 per mm of closing (100 s/m
# for a command in m/s), no change of goal, idle rows skipped (its published configuration; not
# fitted to anything).
RECORDED_MODEL = PROGRESS_BASE + ["--set", "inference.progress_beta=100", "--set",
                                  "inference.delta=0"]
# One progress setting for everybody, chosen on the training rounds of all participants pooled.
PROGRESS_GRID = [(bp, h) for bp in (10, 30, 100, 300) for h in (0, 0.1, 0.3, 1)]
# Progress with a floor: Δ per commanded row (s = 0: idle rows have no transition), tiny values
# that cap the log-odds at about ln(1/Δ) nats so a belief can come back when the commands turn,
# as the recorded system's 1e-100 floor lets it (Δ = 0 is the recorded constants' point).
FLOOR_GRID = [(bp, d) for bp in (30, 50, 100, 200, 300) for d in (0, 1e-12, 1e-8, 1e-6, 1e-4)]
# Training-round diagnosis (docs/real-data.md): parts of a round, by time and distance.
EARLY_S = 1.0
MIDDLE_S = 3.0
NEAR_GOAL_M = 0.05
PARTS = ["first 1 s", "1–3 s", "later, > 5 cm from the goal", "later, within 5 cm"]
# A lapse (ε-contaminated) likelihood, screened on the training rounds by a replay of RBII-2
# (docs/real-data.md): P(u | g) = (1 − ε) P_β(u | g) + ε P_uniform(u), the directions of u on the
# sphere, on progress (von Mises–Fisher, concentration β_p |u|) and on the angle of the row's own
# command; with Δ per commanded row as in the floor grid.
LAPSE_EPS = (0, 1e-3, 1e-2, 0.1, 0.5)
LAPSE_FLOORS = (0, 1e-12, 1e-8, 1e-4)
LAPSE_BETAS = {"progress": (30, 50, 100, 200, 300), "angle": (2, 5, 10, 20, 50)}
# The angle likelihood on the row's own command: a window shorter than one row.
ANGLE_OWN_ROW = IDLE_OFF + ["--set", "inference.kappa=0", "--set", "inference.delta=0",
                            "--set", "inference.window_s=0.001"]
# The potential field's repulsion (docs/model.md, § Autonomy policy): k_r (m³/s) and ρ0 (m).
REPULSION_K = 2e-5
REPULSION_RANGE_M = 0.15
REPLAY_TOLERANCE = 1e-9
# Oracle analysis on the test rounds (chosen with the test labels; not a result): the progress
# family's β_p × Δ grid, finer where the trade-off crosses the goal's bound on % ic.
ORACLE_GRID = [(bp, d) for bp in (20, 30, 40, 44, 48, 50, 52, 60, 100, 200, 300)
               for d in (0, 1e-12, 1e-8, 1e-4, 1e-3, 3e-3, 1e-2)]
GOAL_LOG_LOSS = 0.1


class InputError(Exception):
    pass


def rounds_of(spec):
    m = re.fullmatch(r"(\d+)-(\d+)", spec)
    if not m or int(m.group(1)) > int(m.group(2)):
        raise InputError(f"expected a round range like 1-5, got '{spec}'")
    return list(range(int(m.group(1)), int(m.group(2)) + 1))


def participants(data_dir):
    found = {}
    for name in sorted(os.listdir(data_dir)):
        m = re.fullmatch(r"(.+)_r(\d+)", name)
        if m and os.path.isdir(os.path.join(data_dir, name)):
            found.setdefault(m.group(1), {})[int(m.group(2))] = os.path.join(data_dir, name)
    if not found:
        raise InputError(f"{data_dir}: no <participant>_rNN folders")
    return found


def run(cmd):
    r = subprocess.run(cmd, capture_output=True, text=True)
    if r.returncode != 0:
        raise InputError(" ".join(cmd) + ": " + r.stderr.strip())
    return r.stdout


def infer(telos, folder, extra, tmp):
    summary = os.path.join(tmp, "summary.json")
    run([telos, "infer", "--goals", os.path.join(folder, "goals.yaml"),
         os.path.join(folder, "log.csv"), "--summary", summary] + extra)
    with open(summary) as f:
        metrics = json.load(f)["metrics"]
    # "<estimator>.<metric>" keys, as in summary.json, back into one dict per estimator.
    by_estimator = {}
    for key, value in metrics.items():
        name, _, field = key.partition(".")
        if name != "task":
            by_estimator.setdefault(name, {})[field] = value
    return by_estimator


def peer_metrics(folder):
    """The recorded system's beliefs scored against log.csv's labels, row by row."""
    path = os.path.join(folder, "peer.csv")
    if not os.path.exists(path):
        return None
    with open(os.path.join(folder, "log.csv")) as f:
        labels = [row["goal"] for row in csv.DictReader(f)]
    with open(path) as f:
        rows = list(csv.DictReader(f))
    if len(rows) != len(labels):
        raise InputError(f"{path}: expected {len(labels)} rows (one per log row), got {len(rows)}")
    cc = ic = 0
    loss = 0.0
    for line, (row, goal) in enumerate(zip(rows, labels), start=2):
        try:
            p_true = float(row["p_" + goal])
            conf = float(row["confidence"])
        except (KeyError, ValueError) as e:
            raise InputError(f"{path}:{line}: expected p_{goal} and confidence numbers ({e})")
        confident = conf > DELTA1
        cc += confident and row["map"] == goal
        ic += confident and row["map"] != goal
        loss -= math.log(max(p_true, 1e-15))
    n = len(rows)
    return {"correct_confident_pct": 100.0 * cc / n, "incorrect_confident_pct": 100.0 * ic / n,
            "log_loss": loss / n}


def fit_beta(telos, folders, seed):
    out = run([telos, "fit-beta", "--goals", os.path.join(folders[0], "goals.yaml"),
               "--seed", str(seed)] + [os.path.join(f, "log.csv") for f in folders])
    m = re.match(r"beta\* = (\S+)", out)
    if not m:
        raise InputError("unexpected fit-beta output: " + out.splitlines()[0])
    return float(m.group(1))


def fit(telos, folders, params, seed, out, extra=()):
    """telos fit on the training rounds; `extra` may name the estimator (--estimator)."""
    run([telos, "fit", "--goals", os.path.join(folders[0], "goals.yaml"), "--params", params,
         "--folds", str(min(5, len(folders))), "--seed", str(seed), "--out", out] +
        list(extra) + [os.path.join(f, "log.csv") for f in folders])
    with open(out) as f:
        return json.load(f)


def progress_setting(bp, h):
    return PROGRESS_BASE + ["--set", f"inference.progress_beta={bp!r}", "--set",
                            f"inference.switch_rate_hz={h!r}"]


def floor_setting(bp, d):
    return PROGRESS_BASE + ["--set", f"inference.progress_beta={bp!r}", "--set",
                            f"inference.delta={d!r}"]


def summarise(scores):
    """Mean % correct-confident, % incorrect-confident and log-loss of per-round metrics, and
    the median log-loss."""
    if not scores:
        raise InputError("no rounds to summarise (e.g. no clean training round)")
    out = {k: mean([m[k] for m in scores]) for k in
           ("correct_confident_pct", "incorrect_confident_pct", "log_loss")}
    out["median_log_loss"] = median([m["log_loss"] for m in scores])
    return out


def choose_floor_setting(telos, groups, train_rounds, tmp):
    """Three choices on the floor grid, all on the training rounds of all participants pooled:
    the lowest mean per-round log-loss (Eq. 8's criterion); the goal's own terms — the highest
    mean % correct-confident among the points whose mean % incorrect-confident is no higher
    than the recorded constants' (β_p = 100 s/m, Δ = 0), ties to the lower log-loss; and the
    lowest mean log-loss over the clean training rounds only (those whose commands favour
    their labelled goal on most commanded rows, `round_contradicts_label`). Returns the three
    points and the summaries over all and over the clean training rounds."""
    folders = [by_round[r] for by_round in groups.values() for r in train_rounds
               if r in by_round]
    clean = [not round_contradicts_label(f) for f in folders]
    scores = {p: [infer(telos, f, floor_setting(*p), tmp)["rbii-2"] for f in folders]
              for p in FLOOR_GRID}
    summary = {p: summarise(ms) for p, ms in scores.items()}
    clean_summary = {p: summarise([m for m, c in zip(ms, clean) if c])
                     for p, ms in scores.items()}
    by_mean = min(FLOOR_GRID, key=lambda p: summary[p]["log_loss"])
    ceiling = summary[(100, 0)]["incorrect_confident_pct"]
    allowed = [p for p in FLOOR_GRID if summary[p]["incorrect_confident_pct"] <= ceiling]
    by_goal = max(allowed, key=lambda p: (summary[p]["correct_confident_pct"],
                                          -summary[p]["log_loss"]))
    by_clean = min(FLOOR_GRID, key=lambda p: clean_summary[p]["log_loss"])
    return (by_mean, by_goal, by_clean), summary, clean_summary


def goal_positions(folder):
    """The goals of a round's goals.yaml as {name: (x, y, z)} (the data's own simple layout)."""
    path = os.path.join(folder, "goals.yaml")
    with open(path) as f:
        text = f.read()
    found = re.findall(r"name:\s*(\S+)\s*\n\s*position:\s*\[([^\]]*)\]", text)
    if not found:
        raise InputError(f"{path}: expected goals with name: and position: [x, y, z]")
    return {name: tuple(float(v) for v in pos.split(",")) for name, pos in found}


def labelled_rows(folder):
    """The rows of a round's log.csv with t, x, y, z, vx, vy, vz as numbers and its goal label."""
    path = os.path.join(folder, "log.csv")
    keys = ("t", "x", "y", "z", "vx", "vy", "vz")
    with open(path) as f:
        rows = list(csv.DictReader(f))
    for line, row in enumerate(rows, start=2):
        try:
            for k in keys:
                row[k] = float(row[k])
            row["goal"] = row["goal"].strip()
        except (KeyError, TypeError, ValueError, AttributeError):
            raise InputError(f"{path}:{line}: expected numbers in {','.join(keys)} and a goal")
    return rows


def favoured_goal(row, goals):
    """The goal the row's command closes in on fastest along the straight line to it, or None
    for an idle row."""
    u = [row[k] for k in ("vx", "vy", "vz")]
    if math.sqrt(sum(c * c for c in u)) <= 1e-9:
        return None
    p = [row[k] for k in ("x", "y", "z")]

    def progress(g):
        d = [a - b for a, b in zip(g, p)]
        n = math.sqrt(sum(c * c for c in d))
        return sum(a * b for a, b in zip(u, d)) / n if n > 0 else 0.0
    return max(goals, key=lambda name: progress(goals[name]))


def round_contradicts_label(folder):
    """True when the round's commands favour another goal than its label on most commanded
    rows (`favoured_goal`)."""
    goals = goal_positions(folder)
    log = labelled_rows(folder)
    commanded = [(fav, row["goal"]) for fav, row in
                 ((favoured_goal(row, goals), row) for row in log) if fav]
    agree = sum(fav == goal for fav, goal in commanded)
    return 2 * agree < len(commanded)


def diagnose(telos, groups, train_rounds, tmp):
    """Where RBII-2 at the recorded constants is right, wrong or unsure on the training rounds:
    rows by part of the round (first second, to 3 s, later and farther than 5 cm from the true
    goal, later and within 5 cm) and by whether the round's commands favour its labelled goal
    on most commanded rows (`clean`) or the other (`contradicting`). Returns
    {(kind, part): [rows, correct-confident, incorrect-confident, summed log-loss]} and, for
    clean rounds, how many incorrect-confident rows follow a last command for the wrong goal and
    how they spread over the rounds."""
    table = {}
    # Incorrect-confident rows in clean rounds: after a wrong last command, all, per round.
    wrong_last = [0, 0, {}]
    beliefs = os.path.join(tmp, "beliefs.csv")
    for by_round in groups.values():
        for r in train_rounds:
            if r not in by_round:
                continue
            folder = by_round[r]
            goals = goal_positions(folder)
            run([telos, "infer", "--goals", os.path.join(folder, "goals.yaml"),
                 os.path.join(folder, "log.csv"), "--out", beliefs] + RECORDED_MODEL)
            log = labelled_rows(folder)
            with open(beliefs) as f:
                rows = [b for b in csv.DictReader(f) if b["estimator"] == "rbii-2"]
            favoured = [favoured_goal(row, goals) for row in log]
            kind = "contradicting" if round_contradicts_label(folder) else "clean"
            last = None
            for row, b, fav in zip(log, rows, favoured):
                last = fav or last
                goal, t = row["goal"], row["t"]
                if goal not in goals:
                    raise InputError(f"{folder}: goal '{goal}' is not in goals.yaml")
                dist = math.dist([row[k] for k in ("x", "y", "z")], goals[goal])
                part = PARTS[0 if t < EARLY_S else 1 if t < MIDDLE_S else
                             2 if dist > NEAR_GOAL_M else 3]
                cell = table.setdefault((kind, part), [0, 0, 0, 0.0])
                confident = float(b["confidence"]) > DELTA1
                cell[0] += 1
                cell[1] += confident and b["map"] == goal
                cell[2] += confident and b["map"] != goal
                cell[3] -= math.log(max(float(b["p_" + goal]), 1e-15))
                if kind == "clean" and confident and b["map"] != goal:
                    wrong_last[1] += 1
                    name = os.path.basename(folder)
                    wrong_last[2][name] = wrong_last[2].get(name, 0) + 1
                    wrong_last[0] += last is not None and last != goal
    return table, wrong_last


def choose_progress_setting(telos, groups, train_rounds, tmp):
    """The grid point with the lowest mean and the one with the lowest median per-round log-loss
    over every participant's training rounds (never a test round)."""
    losses = {}
    for point in PROGRESS_GRID:
        losses[point] = [infer(telos, by_round[r], progress_setting(*point), tmp)["rbii-2"]
                         ["log_loss"] for by_round in groups.values() for r in train_rounds
                         if r in by_round]
    by_mean = min(PROGRESS_GRID, key=lambda p: mean(losses[p]))
    by_median = min(PROGRESS_GRID, key=lambda p: median(losses[p]))
    return by_mean, by_median, losses


def evaluate(args):
    groups = participants(args.data_dir)
    train_rounds, test_rounds = rounds_of(args.train), rounds_of(args.test)
    rows = {}  # label -> list of per-round metric dicts

    def add(label, metrics):
        rows.setdefault(label, []).append(metrics)

    fitted = []
    with tempfile.TemporaryDirectory() as tmp:
        by_mean, by_median, grid_losses = choose_progress_setting(args.telos, groups,
                                                                  train_rounds, tmp)
        floor_choice, floor_summary, floor_clean = choose_floor_setting(args.telos, groups,
                                                                        train_rounds, tmp)
        floor_by_mean, floor_by_goal, floor_by_clean = floor_choice
        diagnosis = diagnose(args.telos, groups, train_rounds, tmp)
        for who, by_round in groups.items():
            train = [by_round[r] for r in train_rounds if r in by_round]
            test = [by_round[r] for r in test_rounds if r in by_round]
            if len(train) < 2 or not test:
                raise InputError(f"{who}: expected at least 2 training and 1 test round")
            beta = fit_beta(args.telos, train, args.seed)
            small_path = os.path.join(tmp, "fit-small.json")
            large_path = os.path.join(tmp, "fit-large.json")
            small = fit(args.telos, train, FIT_SMALL, args.seed, small_path)
            large = fit(args.telos, train, FIT_LARGE, args.seed, large_path)
            idle_off_path = os.path.join(tmp, "fit-idle-off.json")
            idle_path = os.path.join(tmp, "fit-idle.json")
            idle_off = fit(args.telos, train, FIT_LARGE, args.seed, idle_off_path, IDLE_OFF)
            idle = fit(args.telos, train, FIT_IDLE, args.seed, idle_path)
            own_path = os.path.join(tmp, "fit-adaptive.json")
            own = fit(args.telos, train, FIT_ADAPTIVE, args.seed, own_path,
                      IDLE_OFF + ["--estimator", "rbii-2-adaptive"])
            memory_path = os.path.join(tmp, "fit-memory.json")
            memory = fit(args.telos, train, FIT_MEMORY, args.seed, memory_path)
            progress_path = os.path.join(tmp, "fit-progress.json")
            progress = fit(args.telos, train, FIT_PROGRESS, args.seed, progress_path,
                           PROGRESS_BASE)
            median_path = os.path.join(tmp, "fit-progress-median.json")
            progress_median = fit(args.telos, train, FIT_PROGRESS, args.seed, median_path,
                                  PROGRESS_BASE + ["--loss", "median"])
            fitted.append((who, beta, small, large, idle_off, idle, own, memory, progress,
                           progress_median))
            for folder in test:
                base = infer(args.telos, folder, [], tmp)
                for e in ["amnesic", "memory", "rbii-1", "rbii-2", "rbii-2-adaptive"]:
                    add(f"{e}, defaults", base[e])
                add("rbii-2, fitted β (fit-beta)",
                    infer(args.telos, folder, ["--set", f"inference.beta={beta!r}"], tmp)["rbii-2"])
                s = infer(args.telos, folder, ["--params", small_path], tmp)
                add(f"rbii-2, fit {FIT_SMALL}", s["rbii-2"])
                add(f"rbii-2-adaptive, fit's switch_rate_hz", s["rbii-2-adaptive"])
                big = infer(args.telos, folder, ["--params", large_path], tmp)
                add(f"rbii-2, fit {FIT_LARGE}", big["rbii-2"])
                add(f"rbii-2-adaptive, fit's switch_rate_hz, kappa, window_s",
                    big["rbii-2-adaptive"])
                off = infer(args.telos, folder, ["--params", idle_off_path] + IDLE_OFF, tmp)
                add(f"rbii-2, w = s = 0, fit {FIT_LARGE}", off["rbii-2"])
                add("rbii-2-adaptive, w = s = 0, fit's switch_rate_hz, kappa, window_s",
                    off["rbii-2-adaptive"])
                six = infer(args.telos, folder, ["--params", idle_path], tmp)
                add(f"rbii-2, fit {FIT_IDLE}", six["rbii-2"])
                add("rbii-2-adaptive, w = s = 0, no fit (one setting for all)",
                    infer(args.telos, folder, ADAPTIVE_SETTING, tmp)["rbii-2-adaptive"])
                add(f"rbii-2-adaptive, w = s = 0, fit {FIT_ADAPTIVE} on its own log-loss",
                    infer(args.telos, folder, ["--params", own_path] + IDLE_OFF,
                          tmp)["rbii-2-adaptive"])
                add(f"memory, fit {FIT_MEMORY}",
                    infer(args.telos, folder, ["--params", memory_path], tmp)["memory"])
                add(f"rbii-2 progress, w = s = 0, fit {FIT_PROGRESS}",
                    infer(args.telos, folder, ["--params", progress_path] + PROGRESS_BASE,
                          tmp)["rbii-2"])
                add(f"rbii-2 progress, w = s = 0, fit {FIT_PROGRESS} on the median loss",
                    infer(args.telos, folder, ["--params", median_path] + PROGRESS_BASE,
                          tmp)["rbii-2"])
                add(f"rbii-2 progress, one setting (β_p, h) = {by_mean} by training mean",
                    infer(args.telos, folder, progress_setting(*by_mean), tmp)["rbii-2"])
                add(f"rbii-2 progress, one setting (β_p, h) = {by_median} by training median",
                    infer(args.telos, folder, progress_setting(*by_median), tmp)["rbii-2"])
                add("rbii-2 progress, the recorded system's constants (β_p = 100 s/m, h = 0)",
                    infer(args.telos, folder, RECORDED_MODEL, tmp)["rbii-2"])
                add(f"rbii-2 progress with a floor, (β_p, Δ per commanded row) = "
                    f"{floor_by_mean} by training mean",
                    infer(args.telos, folder, floor_setting(*floor_by_mean), tmp)["rbii-2"])
                add(f"rbii-2 progress with a floor, (β_p, Δ per commanded row) = "
                    f"{floor_by_goal} by the goal's terms on training",
                    infer(args.telos, folder, floor_setting(*floor_by_goal), tmp)["rbii-2"])
                add(f"rbii-2 progress with a floor, (β_p, Δ per commanded row) = "
                    f"{floor_by_clean} by the clean training rounds' mean",
                    infer(args.telos, folder, floor_setting(*floor_by_clean), tmp)["rbii-2"])
                peer = peer_metrics(folder)
                if peer:
                    add("recorded system (peer.csv)", peer)
    return rows, fitted, grid_losses, (floor_summary, floor_clean), diagnosis


def autonomy_directions(p, goals):
    """The translation part of u_r(g) for every goal (docs/model.md, § Autonomy policy: attraction
    k_a = 1/s, repulsion from the other goals within ρ0; the scaling to v_max keeps the direction
    and is left out)."""
    out = []
    for g, pg in enumerate(goals):
        v = [a - b for a, b in zip(pg, p)]
        for o, po in enumerate(goals):
            d = [a - b for a, b in zip(p, po)]
            rho = math.sqrt(sum(c * c for c in d))
            if o != g and 0.0 < rho < REPULSION_RANGE_M:
                s = REPULSION_K * (1.0 / rho - 1.0 / REPULSION_RANGE_M) / rho ** 3
                v = [a + s * b for a, b in zip(v, d)]
        out.append(v)
    return out


def replay_rows(folder):
    """A round as the replay needs it: the goal index of each row's label, and per row None (no
    command) or (|u_h|, cos a(g) per goal, a(g) per goal), a(g) = π/2 where u_r(g) vanishes."""
    goals = goal_positions(folder)
    names, positions = list(goals), list(goals.values())
    labels, rows = [], []
    for row in labelled_rows(folder):
        if row["goal"] not in goals:
            raise InputError(f"{folder}: goal '{row['goal']}' is not in goals.yaml")
        labels.append(names.index(row["goal"]))
        u = [row[k] for k in ("vx", "vy", "vz")]
        speed = math.sqrt(sum(c * c for c in u))
        if speed <= 1e-9:
            rows.append(None)
            continue
        cosines = []
        for v in autonomy_directions([row[k] for k in ("x", "y", "z")], positions):
            norm = math.sqrt(sum(c * c for c in v))
            cosines.append(max(-1.0, min(1.0, sum(a * b for a, b in zip(u, v)) / (speed * norm)))
                           if norm > 1e-9 else None)
        rows.append((speed, [0.0 if c is None else c for c in cosines],
                     [math.pi / 2 if c is None else math.acos(c) for c in cosines]))
    return labels, rows


def log_sinh(k):
    return k + math.log1p(-math.exp(-2.0 * k)) - math.log(2.0)


def lapse_evidence(row, family, beta, eps):
    """log((1 − ε) P_β(u | g) / P_uniform(u) + ε) per goal, directions of u on the sphere:
    progress is von Mises–Fisher with concentration κ = β_p |u_h|, ratio κ e^{κ cos a} / sinh κ;
    the angle likelihood e^{−β a} has ratio 2 (1 + β²) e^{−β a} / (1 + e^{−β π}). At ε = 0 the
    normalisers are the same for every goal and the evidence is telos's."""
    speed, cosines, angles = row
    if family == "progress":
        k = beta * speed
        ratios = ([0.0] * len(cosines) if k < 1e-12 else
                  [math.log(k) + k * c - log_sinh(k) for c in cosines])
    else:
        norm = math.log(2.0 * (1.0 + beta * beta)) - math.log1p(math.exp(-beta * math.pi))
        ratios = [norm - beta * a for a in angles]
    if eps == 0:
        return ratios
    return [log_add(math.log1p(-eps) + r, math.log(eps)) for r in ratios]


def log_add(a, b):
    return max(a, b) + math.log1p(math.exp(-abs(a - b)))


def replay(rows, n, family, beta, eps, delta):
    """RBII-2 on one source with w = s = 0 (idle rows leave the belief alone) and Δ per commanded
    row after the first row, in log space as `telos infer` computes it; the beliefs per row."""
    log_b = [-math.log(n)] * n
    out = []
    for i, row in enumerate(rows):
        if row is not None:
            if i > 0 and delta > 0 and n > 1:
                log_b = [log_add(math.log1p(-delta) + log_b[g], math.log(delta / (n - 1)) +
                                 log_sum_exp(log_b[:g] + log_b[g + 1:])) for g in range(n)]
            log_b = [a + e for a, e in zip(log_b, lapse_evidence(row, family, beta, eps))]
            total = log_sum_exp(log_b)
            log_b = [x - total for x in log_b]
        out.append([math.exp(x) for x in log_b])
    return out


def log_sum_exp(values):
    top = max(values)
    return top + math.log(sum(math.exp(x - top) for x in values))


def belief_metrics(beliefs, labels):
    """% correct-confident, % incorrect-confident (δ1) and log-loss of per-row beliefs."""
    cc = ic = 0
    loss = 0.0
    for b, y in zip(beliefs, labels):
        top = max(range(len(b)), key=lambda g: (b[g], -g))
        conf = b[top] - max((x for g, x in enumerate(b) if g != top), default=0.0)
        cc += conf > DELTA1 and top == y
        ic += conf > DELTA1 and top != y
        loss -= math.log(max(b[y], 1e-15))
    n = len(labels)
    return {"correct_confident_pct": 100.0 * cc / n, "incorrect_confident_pct": 100.0 * ic / n,
            "log_loss": loss / n}


def check_replay(telos, folder, rows, tmp, checks):
    """The replay at ε = 0 against `telos infer`'s RBII-2 beliefs on the round, for progress
    (β_p = 100 s/m, Δ = 1e-8) and the row's own angle (β = 2 /rad, Δ = 0); appends the largest
    belief difference of each to `checks`."""
    beliefs = os.path.join(tmp, "replay-check.csv")
    names = list(goal_positions(folder))
    for family, beta, delta, setting in (
            ("progress", 100, 1e-8, floor_setting(100, 1e-8)),
            ("angle", 2, 0, ANGLE_OWN_ROW + ["--set", "inference.beta=2"])):
        run([telos, "infer", "--goals", os.path.join(folder, "goals.yaml"),
             os.path.join(folder, "log.csv"), "--out", beliefs] + setting)
        with open(beliefs) as f:
            told = [[float(b["p_" + g]) for g in names] for b in csv.DictReader(f)
                    if b["estimator"] == "rbii-2"]
        mine = replay(rows, len(names), family, beta, 0, delta)
        worst = max(abs(a - b) for x, y in zip(told, mine) for a, b in zip(x, y))
        if len(told) != len(mine) or worst > REPLAY_TOLERANCE:
            raise InputError(f"{folder}: the {family} replay differs from telos infer by {worst:g}")
        checks.append(worst)


def lapse_screen(telos, groups, train_rounds, tmp, checks):
    """Both families' lapse grids (β × Δ × ε) on the training rounds pooled, by the replay
    (checked against `telos infer` on every round first); returns {(family, β, Δ, ε): (summary
    over all rounds, summary over the clean ones)}."""
    rounds = []
    for by_round in groups.values():
        for r in train_rounds:
            if r in by_round:
                labels, rows = replay_rows(by_round[r])
                check_replay(telos, by_round[r], rows, tmp, checks)
                rounds.append((labels, rows, len(goal_positions(by_round[r])),
                               not round_contradicts_label(by_round[r])))
    out = {}
    for family, betas in LAPSE_BETAS.items():
        for beta in betas:
            for delta in LAPSE_FLOORS:
                for eps in LAPSE_EPS:
                    ms = [(belief_metrics(replay(rows, n, family, beta, eps, delta), labels), c)
                          for labels, rows, n, c in rounds]
                    out[(family, beta, delta, eps)] = (summarise([m for m, _ in ms]),
                                                       summarise([m for m, c in ms if c]))
    return out


def choose_three(points, summary, ceiling):
    """The floor grid's three rules on `points`: the lowest mean log-loss over all training rounds,
    the highest % cc among the points with % ic <= ceiling (ties to the lower log-loss), the lowest
    mean log-loss over the clean training rounds. `summary[p]` is (all, clean)."""
    by_mean = min(points, key=lambda p: summary[p][0]["log_loss"])
    allowed = [p for p in points if summary[p][0]["incorrect_confident_pct"] <= ceiling]
    by_goal = max(allowed, key=lambda p: (summary[p][0]["correct_confident_pct"],
                                          -summary[p][0]["log_loss"])) if allowed else None
    by_clean = min(points, key=lambda p: summary[p][1]["log_loss"])
    return by_mean, by_goal, by_clean


def oracle(telos, groups, test_rounds, tmp, checks):
    """The progress family on the test rounds (β = κ = 0, w = s = 0, β_p × Δ per commanded row)
    by `telos infer`, the same with a lapse ε by the replay (checked on every test round), and the
    recorded system's metrics: what each family can reach at best when chosen with the test
    labels. An oracle analysis, not a result."""
    folders = [by_round[r] for by_round in groups.values() for r in test_rounds
               if r in by_round]
    grid = {p: summarise([infer(telos, f, floor_setting(*p), tmp)["rbii-2"] for f in folders])
            for p in ORACLE_GRID}
    rounds = []
    for folder in folders:
        labels, rows = replay_rows(folder)
        check_replay(telos, folder, rows, tmp, checks)
        rounds.append((labels, rows, len(goal_positions(folder))))
    lapse = {(bp, d, eps): summarise([belief_metrics(replay(rows, n, "progress", bp, eps, d),
                                                     labels) for labels, rows, n in rounds])
             for bp, d in ORACLE_GRID for eps in LAPSE_EPS}
    peers = [peer_metrics(f) for f in folders]
    return {"progress": grid, "progress with a lapse": lapse}, (summarise(peers) if all(peers)
                                                                  else None)


def mean(values):
    return sum(values) / len(values)


def median(values):
    v = sorted(values)
    m = len(v) // 2
    return v[m] if len(v) % 2 else 0.5 * (v[m - 1] + v[m])


def main():
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("data_dir")
    ap.add_argument("--telos", default=os.path.join(os.path.dirname(__file__), "..", "build",
                                                    "default", "tools", "telos"))
    ap.add_argument("--train", default="1-5")
    ap.add_argument("--test", default="6-10")
    ap.add_argument("--seed", type=int, default=1)
    args = ap.parse_args()
    try:
        rows, fitted, grid_losses, floor_summaries, diagnosis = evaluate(args)
        lapse, (oracle_families, oracle_peer), checks = run_screens(args)
    except (InputError, OSError) as e:
        print(f"real_data_benchmark: {e}", file=sys.stderr)
        return 2
    print("| estimator (test rounds) | rounds | % correct-confident | % incorrect-confident "
          "| log-loss |")
    print("|---|---|---|---|---|")
    for label, ms in rows.items():
        ll = [m["log_loss"] for m in ms if m.get("log_loss") is not None]
        print(f"| {label} | {len(ms)} | {mean([m['correct_confident_pct'] for m in ms]):.1f} "
              f"| {mean([m['incorrect_confident_pct'] for m in ms]):.1f} "
              f"| {mean(ll):.3f} |" if ll else
              f"| {label} | {len(ms)} | {mean([m['correct_confident_pct'] for m in ms]):.1f} "
              f"| {mean([m['incorrect_confident_pct'] for m in ms]):.1f} | – |")
    print()
    print("| participant | β* (fit-beta) | fit β, h (Hz) | fit β, h, κ (1/m), W (s) "
          "| the same with w = s = 0 | fit β, h, κ, W, w, s |")
    print("|---|---|---|---|---|---|")
    for who, beta, small, large, idle_off, idle, *_ in fitted:
        sp = small["parameters"]
        print(f"| {who} | {beta:.3g} | {sp['beta']:.3g}, {sp['switch_rate_hz']:.3g} "
              f"| {values(large)} | {values(idle_off)} | {values(idle)} |")
    print()
    print("Flags (a parameter at a bound of its range, or flat):")
    print()
    print("| participant | fit β, h, κ, W | the same with w = s = 0 | fit β, h, κ, W, w, s |")
    print("|---|---|---|---|")
    for who, _, _, large, idle_off, idle, *_ in fitted:
        print(f"| {who} | {flags(large)} | {flags(idle_off)} | {flags(idle)} |")
    print()
    print("| participant | rbii-2-adaptive, w = s = 0: h (Hz), κ (1/m), W (s), β grid max (1/rad) "
          "| its flags | memory: λ (1/m) | its flags |")
    print("|---|---|---|---|---|")
    for who, _, _, _, _, _, own, memory, *_ in fitted:
        print(f"| {who} | {values(own)} | {flags(own)} | {values(memory)} | {flags(memory)} |")
    print()
    print("| participant | rbii-2 progress: β_p (s/m), h (Hz) | its flags "
          "| the same on the median loss | its flags |")
    print("|---|---|---|---|---|")
    for who, *_, progress, progress_median in fitted:
        print(f"| {who} | {values(progress)} | {flags(progress)} | {values(progress_median)} "
              f"| {flags(progress_median)} |")
    print()
    print("Training rounds, all participants: RBII-2 progress on the grid (β = κ = 0, w = s = 0)")
    print()
    print("| β_p (s/m) | h (Hz) | mean log-loss | median log-loss |")
    print("|---|---|---|---|")
    for (bp, h), losses in grid_losses.items():
        print(f"| {bp} | {h} | {mean(losses):.3f} | {median(losses):.3f} |")
    print()
    print("Training rounds, all participants: RBII-2 progress with a floor (β = κ = 0, "
          "w = s = 0, Δ per commanded row); all rounds, then the clean ones")
    print()
    print("| β_p (s/m) | Δ | % cc | % ic | mean log-loss | median log-loss "
          "| clean: % cc | % ic | mean log-loss |")
    print("|---|---|---|---|---|---|---|---|---|")
    floor_summary, floor_clean = floor_summaries
    for (bp, d), m in floor_summary.items():
        c = floor_clean[(bp, d)]
        print(f"| {bp} | {d:g} | {m['correct_confident_pct']:.1f} "
              f"| {m['incorrect_confident_pct']:.2f} | {m['log_loss']:.3f} "
              f"| {m['median_log_loss']:.3f} | {c['correct_confident_pct']:.1f} "
              f"| {c['incorrect_confident_pct']:.2f} | {c['log_loss']:.3f} |")
    print()
    print_diagnosis(*diagnosis)
    print()
    print_lapse(lapse)
    print_oracle(oracle_families, oracle_peer)
    print()
    print(f"The replay was checked against telos infer {len(checks)} times (each training and "
          f"test round, progress and angle at ε = 0): largest belief difference "
          f"{max(checks, default=0.0):.1e}.")
    return 0


def print_diagnosis(table, wrong_last):
    print("Training rounds, all participants: where RBII-2 at the recorded constants "
          "(β_p = 100 s/m, Δ = 0) is right, wrong or unsure")
    print()
    print("| rounds | part of the round | rows | % correct-confident | % incorrect-confident "
          "| % uncertain | share of the summed log-loss |")
    print("|---|---|---|---|---|---|---|")
    total = sum(cell[3] for cell in table.values())
    order = {part: i for i, part in enumerate(PARTS)}
    for (kind, part), (n, cc, ic, loss) in sorted(table.items(),
                                                  key=lambda kv: (kv[0][0], order[kv[0][1]])):
        print(f"| {kind} | {part} | {n} | {100.0 * cc / n:.1f} | {100.0 * ic / n:.1f} "
              f"| {100.0 * (n - cc - ic) / n:.1f} | {100.0 * loss / total:.1f} % |")
    print()
    print(f"Incorrect-confident rows of the clean training rounds: {wrong_last[1]}, of which "
          f"{wrong_last[0]} follow a last command that favours the other goal; by round: "
          + ", ".join(f"{name} {n}" for name, n in sorted(wrong_last[2].items(),
                                                          key=lambda kv: -kv[1])) + ".")


def run_screens(args):
    """The lapse screen on the training rounds, the oracle analysis on the test rounds, and the
    largest belief difference of each check of the replay against `telos infer`."""
    groups = participants(args.data_dir)
    checks = []
    with tempfile.TemporaryDirectory() as tmp:
        lapse = lapse_screen(args.telos, groups, rounds_of(args.train), tmp, checks)
        return lapse, oracle(args.telos, groups, rounds_of(args.test), tmp, checks), checks


def print_lapse(screen):
    print("Training rounds, all participants: a lapse likelihood by the replay (w = s = 0, "
          "Δ = 0, κ = 0; the angle of the row's own command); all rounds, then the clean ones")
    print()
    print("| likelihood | β_p (s/m) or β (1/rad) | ε | % cc | % ic | mean log-loss "
          "| median log-loss | clean: % cc | % ic | mean log-loss |")
    print("|---|---|---|---|---|---|---|---|---|---|")
    for (family, beta, delta, eps), (a, c) in screen.items():
        if delta == 0:
            print(f"| {family} | {beta} | {eps:g} | {a['correct_confident_pct']:.1f} "
                  f"| {a['incorrect_confident_pct']:.2f} | {a['log_loss']:.3f} "
                  f"| {a['median_log_loss']:.3f} | {c['correct_confident_pct']:.1f} "
                  f"| {c['incorrect_confident_pct']:.2f} | {c['log_loss']:.3f} |")
    print()
    print("Training rounds: the floor grid's three rules over β × Δ (Δ ∈ "
          + ", ".join(f"{d:g}" for d in LAPSE_FLOORS) + ") without a lapse (ε = 0) and with one "
          "(any ε of the grid); the % ic ceiling is progress at the recorded constants'")
    print()
    print("| likelihood | rule | ε = 0: (β, Δ) | % cc | % ic | mean | clean mean "
          "| with a lapse: (β, Δ, ε) | % cc | % ic | mean | clean mean |")
    print("|---|---|---|---|---|---|---|---|---|---|---|---|")
    ceiling = screen[("progress", 100, 0, 0)][0]["incorrect_confident_pct"]
    rules = ("training mean", "the goal's terms", "clean training mean")
    for family in LAPSE_BETAS:
        points = [p for p in screen if p[0] == family]
        plain = choose_three([p for p in points if p[3] == 0], screen, ceiling)
        lapse = choose_three(points, screen, ceiling)
        for rule, p, q in zip(rules, plain, lapse):
            print(f"| {family} | {rule} | {lapse_cells(p, screen, False)} "
                  f"| {lapse_cells(q, screen, True)} |")
    print()


def lapse_cells(point, screen, with_eps):
    """A choice's point, (β, Δ) or (β, Δ, ε), and its training metrics, as table cells."""
    if point is None:
        return " | ".join(["none"] + ["–"] * 4)
    a, c = screen[point]
    label = "(" + ", ".join(f"{v:g}" for v in point[1:4 if with_eps else 3]) + ")"
    return (f"{label} | {a['correct_confident_pct']:.1f} | {a['incorrect_confident_pct']:.2f} "
            f"| {a['log_loss']:.3f} | {c['log_loss']:.3f}")


def print_oracle(families, peer):
    print("ORACLE ANALYSIS, NOT A RESULT: the progress family (β = κ = 0, w = s = 0, β_p × Δ per "
          "commanded row; by telos infer) and the same with a lapse ε (by the replay) on the "
          "test rounds, each point chosen with the test rounds' labels")
    print()
    if peer is None:
        print("(no peer.csv on every test round: no bounds to compare with)")
        return
    cc_min, ic_max = peer["correct_confident_pct"], peer["incorrect_confident_pct"] / 2
    print(f"Bounds: % cc ≥ {cc_min:.2f} (the recorded system's), % ic ≤ {ic_max:.3f} (half "
          f"its), log-loss ≤ {GOAL_LOG_LOSS}; " + ", ".join(
              f"{name}: {len(grid)} points" for name, grid in families.items()) + ".")
    print()
    print("| family | question (test rounds, oracle) | (β_p, Δ[, ε]) | % cc | % ic | log-loss |")
    print("|---|---|---|---|---|---|")
    for name, grid in families.items():
        ic_ok = [p for p in grid if grid[p]["incorrect_confident_pct"] <= ic_max]
        cc_ok = [p for p in grid if grid[p]["correct_confident_pct"] >= cc_min]
        both = [p for p in ic_ok if p in cc_ok]
        for text, points, key, pick in (
                ("the highest % cc with % ic within its bound", ic_ok, "correct_confident_pct",
                 max),
                ("the lowest log-loss with % ic within its bound", ic_ok, "log_loss", min),
                ("the lowest log-loss with % cc and % ic within their bounds", both, "log_loss",
                 min),
                ("the lowest % ic with % cc within its bound", cc_ok, "incorrect_confident_pct",
                 min)):
            best = pick(points, key=lambda p: grid[p][key]) if points else None
            print(f"| {name} | {text} | "
                  + (oracle_cells(best, grid) if best else "no grid point | – | – | –") + " |")
    print()
    print_front(families["progress"])


def print_front(grid):
    """The points no other point beats on both % cc and % ic, one per distinct pair (the lowest
    log-loss of those that share it)."""
    print("The progress grid's points that no other point beats on both % cc and % ic (oracle; "
          "of points with the same pair, the one with the lowest log-loss):")
    print()
    print("| (β_p, Δ) | % cc | % ic | log-loss |")
    print("|---|---|---|---|")
    pair = {p: (grid[p]["correct_confident_pct"], grid[p]["incorrect_confident_pct"])
            for p in grid}
    best = {}
    for p in grid:
        if pair[p] not in best or grid[p]["log_loss"] < grid[best[pair[p]]]["log_loss"]:
            best[pair[p]] = p
    front = [p for key, p in best.items() if not any(
        o != key and o[0] >= key[0] and o[1] <= key[1] for o in best)]
    for p in sorted(front, key=lambda p: pair[p][1]):
        print(f"| {oracle_cells(p, grid)} |")


def oracle_cells(point, grid):
    m = grid[point]
    return ("(" + ", ".join(f"{v:g}" for v in point) + f") | {m['correct_confident_pct']:.1f} "
            f"| {m['incorrect_confident_pct']:.2f} | {m['log_loss']:.3f}")


def values(fit_json):
    return ", ".join(f"{v:.3g}" for v in fit_json["parameters"].values())


def flags(fit_json):
    short = {"at_lower_bound": "low", "at_upper_bound": "high", "flat": "flat"}
    return ", ".join(f"{k} {' '.join(short[n] for n, v in f.items() if v)}"
                     for k, f in fit_json["flags"].items() if any(f.values())) or "–"


if __name__ == "__main__":
    sys.exit(main())
