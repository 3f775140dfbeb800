"""Sweep and study databases (SQLite, written by `telos sweep` and `telos study`) as tidy pandas
DataFrames, with each swept value typed by its axis."""

import sqlite3

import pandas as pd
import yaml

from telos import _telos


def _typed(key, texts):
    """The values of one axis, typed: the numeric inference parameters as float, other axes as
    YAML reads them (int, float or bool when every value is one), else the text. A cell without
    this axis (a study's cells differ in their keys) has None (NaN in a float column)."""
    present = [t for t in texts if isinstance(t, str)]
    if key.startswith("inference.") and key[len("inference."):] in _telos.INFERENCE_PARAMETERS:
        return [float(t) if isinstance(t, str) else float("nan") for t in texts]
    values = {t: yaml.safe_load(t) for t in present}
    for kind in (bool, int):
        if present and len(present) == len(texts) and all(type(v) is kind
                                                          for v in values.values()):
            return [values[t] for t in texts]
    if present and all(type(v) in (int, float) for v in values.values()):
        return [float(values[t]) if isinstance(t, str) else float("nan") for t in texts]
    return [t if isinstance(t, str) else None for t in texts]


def _connect(path):
    # Read-only, so a typo in the path is an error instead of a new empty database.
    return sqlite3.connect(f"file:{path}?mode=ro", uri=True)


def read_sweep(path):
    """One row per (cell, trial, metric): cell, trial, seed, status, one column per swept key
    (typed), metric and value (float; NaN where the metric is undefined)."""
    with _connect(path) as db:
        cells = pd.read_sql_query("SELECT cell, key, value FROM cells ORDER BY cell, axis", db)
        rows = pd.read_sql_query(
            "SELECT t.cell, t.trial, t.seed, t.status, m.name AS metric, m.value "
            "FROM trials t JOIN metrics m ON m.cell = t.cell AND m.trial = t.trial "
            "ORDER BY t.cell, t.trial, m.position", db)
    rows["value"] = rows["value"].astype(float)
    if cells.empty:
        return rows
    wide = cells.pivot(index="cell", columns="key", values="value")
    keys = list(dict.fromkeys(cells["key"]))
    typed = pd.DataFrame({k: _typed(k, list(wide[k])) for k in keys}, index=wide.index)
    out = rows.merge(typed, left_on="cell", right_index=True, how="left")
    return out[["cell", "trial", "seed", "status", *keys, "metric", "value"]]


def read_study(path):
    """A study database: {'trials': read_sweep(path), 'subjects', 'subject_params',
    'cross_log_loss', 'study_info'} as DataFrames."""
    out = {"trials": read_sweep(path)}
    with _connect(path) as db:
        for table in ("subjects", "subject_params", "cross_log_loss", "study_info"):
            out[table] = pd.read_sql_query(f"SELECT * FROM {table}", db)
    return out
