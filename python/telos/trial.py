"""One trial of a scenario from Python: the trace as a pandas DataFrame, the summary as a dict."""

import json
import os
from dataclasses import dataclass, field

import numpy as np
import pandas as pd

from telos import _telos


def _column(values):
    """A trace column as a numpy array: float (None as NaN), int, or object for labels."""
    present = [v for v in values if v is not None]
    if present and all(isinstance(v, str) for v in present):
        return np.array(["" if v is None else v for v in values], dtype=object)
    if present and all(isinstance(v, int) for v in present) and len(present) == len(values):
        return np.array(values, dtype=np.int64)
    return np.array([np.nan if v is None else v for v in values], dtype=np.float64)


@dataclass
class Trial:
    """What `run` returns: the per-tick trace, each column's unit, summary.json as a dict."""

    trace: pd.DataFrame
    units: dict
    summary: dict
    status: str
    summary_json: str = field(repr=False, default="")

    def trace_records(self):
        """The trace as a numpy structured array (one record per tick)."""
        return self.trace.to_records(index=False)


def run(scenario, seed=None, sets=()):
    """Runs one trial, as `telos run SCENARIO [--seed N] [--set k=v ...]` does.

    `scenario` is a path or a `Scenario` from `load_scenario` (then `sets` must be empty).
    Raises `InputError` (with file, line and column) for a bad scenario or override.
    """
    if isinstance(scenario, (str, os.PathLike)):
        scenario = _telos.load_scenario(os.fspath(scenario), list(sets))
    elif sets:
        raise ValueError("sets: give the overrides to load_scenario, or pass a path")
    columns, units, summary_text, status = _telos.run_trial(scenario, seed)
    trace = pd.DataFrame({name: _column(values) for name, values in columns.items()})
    return Trial(trace=trace, units=units, summary=json.loads(summary_text), status=status,
                 summary_json=summary_text)
