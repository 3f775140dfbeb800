"""Reading a `telos study` database (docs/study.md) into pandas tables."""
import math
import os
import sqlite3

import pandas as pd

# The design keys that identify a trial across stages and settings (its seed depends on
# exactly these and the study seed).
PAIR_KEYS = ["subject", "task", "goal", "coi", "repetition"]


class ReportError(Exception):
    """Bad input: printed on one line, exit status 2."""


def _table_exists(con, name):
    return con.execute("SELECT count(*) FROM sqlite_master WHERE name = ?", (name,)).fetchone()[0]


def load(path):
    """The study in the database at `path`: a dict with id, seed, version, trials (one row per
    trial: design keys, status and every metric), subjects, params, cross and info."""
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
        info = dict(con.execute("SELECT key, value FROM study_info")) \
            if _table_exists(con, "study_info") else {}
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
               "goal": c.get("operator.goal", ""),
               "coi": int(float(c.get("operator.intent.change_probability", "0"))),
               "repetition": c.get("study.repetition", "0")}
        row.update(metrics.get(cell, {}))
        rows.append(row)
    trials = pd.DataFrame(rows)
    return {"id": sweep[0], "seed": sweep[1], "version": sweep[2], "trials": trials,
            "subjects": subjects, "params": params, "cross": cross, "info": info, "path": path}


def estimators_of(trials):
    """Every estimator with metrics in `trials`, the paper's four first, then any other in name
    order (a database may hold more; the report includes them in its figures' legends only)."""
    names = {c.split(".")[0] for c in trials.columns if c.endswith(".log_loss")
             or c.endswith(".correct_confident_pct")}
    paper = [e for e in ["amnesic", "memory", "rbii-1", "rbii-2"] if e in names]
    return paper + sorted(names - set(paper))


def variants_of(data):
    """The robustness runs the study's `study_info` lists (name, axis, value, scope), each with
    its database's path under the study's folder."""
    out = []
    text = data["info"].get("robustness", "")
    folder = os.path.dirname(os.path.abspath(data["path"]))
    for line in text.splitlines():
        parts = line.split()
        if len(parts) != 4:
            raise ReportError(f"{data['path']}: study_info 'robustness': bad line '{line}'")
        name, axis, value, scope = parts
        out.append({"name": name, "axis": axis, "value": value, "scope": scope,
                    "path": os.path.join(folder, "robustness", name, "study.db")})
    return out


def with_memory_from(data, other):
    """`data` with the memory-based estimator's stage-one metrics taken from `other`, trial by
    trial (matched on the design keys): the study at `data`'s κ with `other`'s λ. Stage one is
    unassisted, so its motion is the same under every λ and κ and only memory's figures move."""
    trials = data["trials"].copy()
    cols = [c for c in trials.columns if c.startswith("memory.")]
    theirs = other["trials"]
    theirs = theirs[theirs.stage == "teleop"].set_index(PAIR_KEYS)[cols]
    mine = trials.stage == "teleop"
    keyed = trials.loc[mine].set_index(PAIR_KEYS)
    missing = keyed.index.difference(theirs.index)
    if len(missing):
        raise ReportError(f"{other['path']}: lacks stage-one trials of {data['path']} "
                          f"(e.g. {missing[0]}): not the same study")
    trials.loc[mine, cols] = theirs.loc[keyed.index, cols].values
    out = dict(data)
    out["trials"] = trials
    return out
