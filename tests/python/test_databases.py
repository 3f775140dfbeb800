"""telos.read_sweep and telos.read_study against the databases `telos sweep` and `telos study`
write, and against `telos run` of the same cell and seed."""

import json
import sqlite3

import pandas as pd
import pytest
import telos
from conftest import SCENARIO, SOURCE, run_cli


@pytest.fixture(scope="module")
def sweep_db(tmp_path_factory):
    work = tmp_path_factory.mktemp("sweep")
    db = work / "s.db"
    run_cli("sweep", "--set", "trial.time_limit_s=2", SCENARIO, "--beta", "0.5,4",
            "--grid", "assistance.estimator=none,rbii-2", "--trials", 2, "--progress", "none",
            "--db", db)
    return db


def test_swept_values_come_back_typed_by_their_axis(sweep_db):
    df = telos.read_sweep(sweep_db)
    assert list(df.columns[:4]) == ["cell", "trial", "seed", "status"]
    assert list(df.columns[-2:]) == ["metric", "value"]
    assert df["inference.beta"].dtype == float
    assert sorted(df["inference.beta"].unique()) == [0.5, 4.0]
    assert sorted(df["assistance.estimator"].unique()) == ["none", "rbii-2"]
    assert df["value"].dtype == float
    # Tidy: one row per (cell, trial, metric), every trial of every cell present.
    assert not df.duplicated(["cell", "trial", "metric"]).any()
    assert df.groupby("cell")["trial"].nunique().tolist() == [2, 2, 2, 2]


def test_every_stored_number_is_the_databases_own(sweep_db):
    df = telos.read_sweep(sweep_db)
    with sqlite3.connect(sweep_db) as db:
        raw = pd.read_sql_query("SELECT cell, trial, name AS metric, value FROM metrics", db)
        texts = dict(db.execute("SELECT cell || ':' || key, value FROM cells").fetchall())
    merged = df.merge(raw, on=["cell", "trial", "metric"], suffixes=("", "_raw"))
    assert len(merged) == len(df) == len(raw)
    assert merged["value"].equals(merged["value_raw"].astype(float))
    for cell, beta in df.drop_duplicates("cell")[["cell", "inference.beta"]].itertuples(
            index=False):
        assert float(texts[f"{cell}:inference.beta"]) == beta


def test_a_stored_trial_is_the_trial_telos_run_gives_for_its_cell_and_seed(sweep_db, tmp_path):
    df = telos.read_sweep(sweep_db)
    row = df[(df["assistance.estimator"] == "rbii-2") & (df["trial"] == 1)].iloc[0]
    sets = ["trial.time_limit_s=2", f"inference.beta={row['inference.beta']!r}",
            "assistance.estimator=rbii-2"]
    run_cli("run", SCENARIO, "--seed", int(row["seed"]), "--out", tmp_path, "--quiet",
            *[f"--set={s}" for s in sets])
    cli = json.loads((tmp_path / "summary.json").read_text())
    trial = df[(df["cell"] == row["cell"]) & (df["trial"] == 1)]
    assert trial["status"].iloc[0] == cli["status"]
    stored = dict(zip(trial["metric"], trial["value"]))
    assert list(stored) == list(cli["metrics"]) or set(stored) == set(cli["metrics"])
    for name, value in cli["metrics"].items():
        if value is None:
            assert stored[name] != stored[name]  # NaN: undefined in this trial
        else:
            assert stored[name] == value, name


def test_a_missing_database_is_an_error_not_an_empty_frame(tmp_path):
    with pytest.raises(Exception, match="unable to open"):
        telos.read_sweep(tmp_path / "nothing.db")


@pytest.fixture(scope="module")
def study_db(tmp_path_factory):
    work = tmp_path_factory.mktemp("study")
    run_cli("study", SOURCE / "scenarios" / "paper" / "study.yaml", "--subjects", 1, "--tasks", 1,
            "--threads", 2, "--progress", "none", "--no-robustness", "--no-report",
            "--out", work / "s")
    return work / "s" / "study.db"


def test_a_study_reads_as_its_trials_and_subject_tables(study_db):
    study = telos.read_study(study_db)
    trials, subjects = study["trials"], study["subjects"]
    with sqlite3.connect(study_db) as db:
        stored = db.execute("SELECT COUNT(*) FROM trials").fetchone()[0]
        betas = dict(db.execute("SELECT subject, beta_star FROM subjects").fetchall())
    assert len(trials.drop_duplicates(["cell", "trial"])) == stored
    # Every subject of the subjects table ran trials, and only they did.
    assert set(trials["study.subject"]) == set(subjects["subject"])
    assert dict(zip(subjects["subject"], subjects["beta_star"])) == betas
    # Cells differ in their keys: the β of assisted cells is a float, NaN where not swept.
    assert trials["inference.beta"].dtype == float
    assert trials["study.repetition"].dtype.kind == "i"
    assert study["subject_params"]["value"].dtype == float
    assert set(study["cross_log_loss"]["subject"]) <= set(subjects["subject"])
