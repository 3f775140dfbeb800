"""telos.run and telos.load_scenario against `telos run` and `telos validate`."""

import json

import numpy as np
import pytest
import telos
from conftest import SCENARIO, run_cli

SETS = ["trial.time_limit_s=3", "assistance.estimator=rbii-2"]


def trace_csv(trial):
    """The trace rendered as telos's CSV writer renders it: numbers shortest-round-trip."""
    def cell(value, kind):
        if kind == "f":
            return "" if np.isnan(value) else telos.format_double(float(value))
        return str(value)

    kinds = [trial.trace[c].dtype.kind for c in trial.trace.columns]
    lines = [",".join(trial.trace.columns)]
    for row in trial.trace.itertuples(index=False):
        lines.append(",".join(cell(v, k) for v, k in zip(row, kinds)))
    return "\n".join(lines) + "\n"


def test_the_trace_is_byte_for_byte_the_clis_trace_csv(work):
    run_cli("run", SCENARIO, "--seed", 5, "--out", work, "--quiet", *[f"--set={s}" for s in SETS])
    trial = telos.run(SCENARIO, seed=5, sets=SETS)
    assert len(trial.trace) > 100
    assert trace_csv(trial) == (work / "trace.csv").read_text()


def test_the_summary_holds_the_clis_status_and_metrics(work):
    run_cli("run", SCENARIO, "--seed", 5, "--out", work, "--quiet", *[f"--set={s}" for s in SETS])
    cli = json.loads((work / "summary.json").read_text())
    trial = telos.run(SCENARIO, seed=5, sets=SETS)
    assert trial.summary["status"] == cli["status"] == trial.status
    assert trial.summary["metrics"] == cli["metrics"]
    assert trial.summary["seed"] == 5


def test_a_trial_repeats_and_another_seed_differs():
    scenario = telos.load_scenario(str(SCENARIO), SETS)
    a = telos.run(scenario, seed=11)
    b = telos.run(scenario, seed=11)
    c = telos.run(scenario, seed=12)
    assert a.trace.equals(b.trace)
    assert not a.trace.equals(c.trace)
    records = a.trace_records()
    assert records.dtype.names == tuple(a.trace.columns)
    assert len(records) == len(a.trace)


def test_overrides_apply_and_change_the_content_hash():
    base = telos.load_scenario(str(SCENARIO))
    changed = telos.load_scenario(str(SCENARIO), ["inference.beta=2.5"])
    assert base.inference.beta == 1.0
    assert changed.inference.beta == 2.5
    assert base.content_hash != changed.content_hash
    assert [g.name for g in base.goals] == ["bottle_left", "bottle_right"]


def test_a_bad_scenario_raises_the_clis_message_with_its_location(work):
    bad = work / "bad.yaml"
    bad.write_text(SCENARIO.read_text().replace("  dt: 0.01\n", "  dt: 0.01\n  colour: red\n"))
    cli = run_cli("validate", bad, check=False)
    assert cli.returncode == 2
    with pytest.raises(telos.InputError) as caught:
        telos.load_scenario(str(bad))
    e = caught.value
    assert isinstance(e, ValueError)
    assert (e.file, e.line, e.column) == (str(bad), 7, 3)
    assert str(e).startswith(f"{bad}:7:3: ")
    assert str(e) in cli.stderr


def test_a_bad_override_names_the_set_option():
    with pytest.raises(telos.InputError, match=r"--set trial\.time_limit_s"):
        telos.load_scenario(str(SCENARIO), ["trial.time_limit_s=soon"])
    with pytest.raises(telos.InputError, match=r"--set: expected key\.path=value"):
        telos.run(SCENARIO, sets=["trial.time_limit_s"])
