"""telos.EstimatorBank and telos.infer against `telos infer` on a synthetic log."""

import math

import numpy as np
import pytest
import telos
from conftest import run_cli

GOALS_YAML = """goals:
  - {name: A, position: [0.4, 0.2, 0.0]}
  - {name: B, position: [0.4, -0.3, 0.0]}
  - {name: C, position: [0.2, 0.0, 0.3], rpy: [0, 1.5707963267948966, 0]}
inference:
  delta: 0.05
  beta: 1.5
"""
MODES = ["translation", "translation", "wrist", "translation", "full"]


def synthetic_log(rows=60, orientation=False):
    """A hand moving from (0.3, 0, 0.1) toward goal A with a wobble: t, pose, u_h, modes."""
    t = 0.1 * np.arange(1, rows + 1)
    s = np.linspace(0.0, 1.0, rows)
    ee = np.column_stack([0.3 + 0.1 * s, 0.2 * s + 0.02 * np.sin(7 * s), 0.1 - 0.1 * s])
    if orientation:
        half = 0.5 * 0.3 * s
        ee = np.column_stack([ee, np.cos(half), np.zeros(rows), np.sin(half), np.zeros(rows)])
    u = np.column_stack([0.1 + 0 * s, 0.2 + 0.05 * np.cos(5 * s), -0.1 + 0 * s,
                         0.1 * np.sin(3 * s), 0 * s, 0.05 + 0 * s])
    modes = [MODES[i % len(MODES)] for i in range(rows)]
    return t, ee, u, modes


def write_log(path, t, ee, u, modes):
    names = ["x", "y", "z", "qw", "qx", "qy", "qz"][: ee.shape[1]]
    lines = [",".join(["t", *names, "vx", "vy", "vz", "wx", "wy", "wz", "mode"])]
    for i in range(len(t)):
        cells = [t[i], *ee[i], *u[i]]
        lines.append(",".join(repr(float(v)) for v in cells) + "," + modes[i])
    path.write_text("\n".join(lines) + "\n")


def beliefs_csv(goals, t, result):
    """`telos infer --out`'s layout, numbers written as telos writes them."""
    f = telos.format_double
    lines = ["t,estimator,map,confidence," + ",".join("p_" + g.name for g in goals) + ",beta_mean"]
    for i in range(len(t)):
        for k, name in enumerate(telos.ESTIMATORS):
            probs = ",".join(f(float(p)) for p in result["probabilities"][i, k])
            beta = f(float(result["beta_mean"][i])) if name == "rbii-2-adaptive" else ""
            lines.append(f"{f(float(t[i]))},{name},{goals[result['map'][i, k]].name},"
                         f"{f(float(result['confidence'][i, k]))},{probs},{beta}")
    return "\n".join(lines) + "\n"


@pytest.mark.parametrize("orientation", [False, True])
def test_batch_inference_is_byte_for_byte_the_clis_beliefs(work, orientation):
    (work / "goals.yaml").write_text(GOALS_YAML)
    t, ee, u, modes = synthetic_log(orientation=orientation)
    write_log(work / "log.csv", t, ee, u, modes)
    run_cli("infer", "--goals", work / "goals.yaml", work / "log.csv", "--out", work / "b.csv")
    goals, config = telos.load_goals(str(work / "goals.yaml"))
    assert (config.delta, config.beta) == (0.05, 1.5)
    result = telos.infer(goals, config, t, ee, u, modes)
    assert result["probabilities"].shape == (len(t), len(telos.ESTIMATORS), 3)
    assert beliefs_csv(goals, t, result) == (work / "b.csv").read_text()


def test_stepping_the_bank_gives_the_batch_beliefs():
    goals = [telos.Goal("A", [0.4, 0.2, 0.0]), telos.Goal("B", [0.4, -0.3, 0.0])]
    t, ee, u, modes = synthetic_log(rows=30)
    config = {"delta": 0.05, "beta": 2.0, "subspace": "full"}
    batch = telos.infer(goals, config, t, ee, u, modes)
    bank = telos.EstimatorBank(goals, config)
    for i in range(len(t)):
        beliefs = bank.step(t[i], ee[i], u[i], modes[i])
        assert np.array_equal(beliefs, batch["probabilities"][i])
        assert bank.map() == list(batch["map"][i])
        assert bank.confidence() == list(batch["confidence"][i])
        assert np.allclose(beliefs.sum(axis=1), 1.0, atol=1e-12)
        assert ((beliefs >= 0) & (beliefs <= 1)).all()
    # Moving toward A: every probabilistic estimator ends believing A.
    assert (beliefs[:, 0] > 0.5).sum() >= 4
    bank.reset()
    assert np.array_equal(bank.step(t[0], ee[0], u[0], modes[0]), batch["probabilities"][0])


def test_before_any_evidence_the_beliefs_are_the_normalised_prior():
    # prior weights [1, 2, 1] normalise to [1/4, 1/2, 1/4]; the amnesic score starts uniform.
    goals = [telos.Goal("A", [0.4, 0.2, 0.0]), telos.Goal("B", [0.4, -0.3, 0.0]),
             telos.Goal("C", [0.2, 0.0, 0.3])]
    bank = telos.EstimatorBank(goals, telos.InferenceConfig(prior=[1.0, 2.0, 1.0]))
    beliefs = bank.beliefs()
    assert beliefs[0] == pytest.approx([1 / 3, 1 / 3, 1 / 3], abs=1e-15)
    for k in range(1, len(telos.ESTIMATORS)):
        assert beliefs[k] == pytest.approx([0.25, 0.5, 0.25], abs=1e-15)
    # A step without a user command gives the memory-based estimator nothing to update on.
    beliefs = bank.step(0.1, [0.3, 0.0, 0.1], None, "full")
    assert beliefs[telos.ESTIMATORS.index("memory")] == pytest.approx([0.25, 0.5, 0.25], abs=1e-15)


def test_bad_input_raises_input_errors_naming_what_was_expected():
    goals = [telos.Goal("A", [0.4, 0.2, 0.0]), telos.Goal("B", [0.4, -0.3, 0.0])]
    with pytest.raises(telos.InputError, match=r"inference\.delta: expected a value in"):
        telos.EstimatorBank(goals, {"delta": 0.7})
    with pytest.raises(telos.InputError, match=r"inference\.gamma: unknown key"):
        telos.EstimatorBank(goals, {"gamma": 1.0})
    bank = telos.EstimatorBank(goals)
    with pytest.raises(telos.InputError, match="unknown control mode 'sideways'"):
        bank.step(0.1, [0.3, 0.0, 0.1], [0.1, 0, 0], "sideways")
    with pytest.raises(telos.InputError, match="ee_position: expected 3 values"):
        bank.step(0.1, [0.3, 0.0], [0.1, 0, 0], "full")
    with pytest.raises(telos.InputError, match="expected finite numbers"):
        bank.step(0.1, [0.3, math.nan, 0.1], [0.1, 0, 0], "full")
    bank.step(0.1, [0.3, 0.0, 0.1], [0.1, 0, 0], "full")
    with pytest.raises(telos.InputError, match="after the previous step"):
        bank.step(0.1, [0.3, 0.0, 0.1], [0.1, 0, 0], "full")
    with pytest.raises(telos.InputError, match="one row per time"):
        telos.infer(goals, None, np.array([0.1, 0.2]), np.zeros((3, 3)), np.zeros((2, 3)))
