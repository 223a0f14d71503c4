"""The engine through Python against the Rust binary: the same numbers to 1e-12."""

import json

import numpy as np
import pytest

import tth
from conftest import load_sequences

TOL = 1e-12


def fig2(root):
    return load_sequences(root / "examples" / "data" / "fig2.json")


def test_trainer_outputs_equal_tth_fit_on_fig2(root, run_tth, tmp_path):
    fit = run_tth(["fit", "--data", root / "examples/data/fig2.json"], tmp_path)
    inputs, targets = fig2(root)
    net = tth.Tth()  # the paper's imitation network, as `tth fit` builds it by default
    report = tth.SupervisedTrainer().train(net, inputs, targets)
    assert report["converged"] and fit["converged"]
    for key in ("epochs", "high_level_units", "max_height", "converged_at", "refused_growth"):
        assert report[key] == fit[key], key
    assert len(report["outputs"]) == len(fit["outputs"]) == 1
    np.testing.assert_allclose(report["outputs"][0], fit["outputs"][0], rtol=0, atol=TOL)
    assert report["sse"] == pytest.approx(fit["sse"], abs=TOL)
    # Growth with the paper's unit numbers, as `tth fit` reports it.
    created = [(c["epoch"], c["event"]["height"]) for c in fit["created"]]
    assert [(c["epoch"], c["height"]) for c in report["created"]] == created
    assert [c["unit"] for c in report["created"]] == [
        e["unit"] for e in net.growth_events
    ]
    assert len(report["history"]) == fit["epochs"]


def test_stepping_by_hand_equals_tth_fit(root, run_tth, tmp_path):
    """Ring's online rule driven from Python (reset, step, learn_targets) for as many epochs as
    `tth fit` ran gives the binary's outputs."""
    fit = run_tth(["fit", "--data", root / "examples/data/fig2.json"], tmp_path)
    inputs, targets = fig2(root)
    net = tth.Tth(inputs=4, outputs=4)
    created = 0
    for _ in range(fit["epochs"]):
        for xs, ts in zip(inputs, targets):
            net.reset()
            for x, t in zip(xs, ts):
                net.step(x)
                created += net.learn_targets(t)
    assert created == net.high_level_units == fit["high_level_units"]
    net.reset()
    outputs = np.array([net.step(x) for x in inputs[0]])
    np.testing.assert_allclose(outputs, fit["outputs"][0], rtol=0, atol=TOL)
    units = [e["unit"] for e in net.growth_events]
    assert units == list(range(8, 8 + len(units)))  # after 4 inputs and 4 outputs
    assert all(e["to"] < e["unit"] and e["from"] < 4 for e in net.growth_events)


def test_learn_errors_is_learn_targets_by_another_name():
    a, b = tth.Tth(), tth.Tth()
    x, t = np.array([0.0, 1.0, 0.0, 0.0]), np.array([0.0, 1.0, 0.0, 0.0])
    for _ in range(5):
        a.step(x)
        a.learn_targets(t)
        out = b.step(x)
        b.learn_errors(t - out)
    assert a == b
    # A delayed learn (lag 1) is allowed up to max_lag and refused past it.
    b.step(x)
    b.step(x)
    b.learn_errors(np.zeros(4), lag=1)
    with pytest.raises(tth.InputError, match="exceeds the configured maximum of 1"):
        b.learn_errors(np.zeros(4), lag=2)


def test_missing_targets_as_nan_rows_or_none_equal_tth_fit(root, run_tth, tmp_path):
    """The delayed-answer task: targets only on the last step of each sequence."""
    a, b, c = [1, 0, 0], [0, 1, 0], [0, 0, 1]
    data = {
        "inputs": 3,
        "outputs": 1,
        "sequences": [
            [{"input": a, "target": None}, {"input": c, "target": [0]}],
            [{"input": b, "target": None}, {"input": c, "target": [1]}],
        ],
    }
    path = tmp_path / "recall.json"
    path.write_text(json.dumps(data))
    fit = run_tth(["fit", "--data", path, "--epochs", 200], tmp_path)
    inputs, nan_targets = load_sequences(path)
    none_targets = [[None, [0.0]], [None, [1.0]]]
    reports = []
    for targets in (nan_targets, none_targets):
        net = tth.Tth({"inputs": 3, "outputs": 1})
        reports.append(tth.SupervisedTrainer(max_epochs=200).train(net, inputs, targets))
    for r in reports:
        assert r["converged"] and r["epochs"] == fit["epochs"]
        assert r["high_level_units"] == fit["high_level_units"] >= 1
        for got, want in zip(r["outputs"], fit["outputs"]):
            np.testing.assert_allclose(got, want, rtol=0, atol=TOL)
    with pytest.raises(tth.InputError, match="some targets are NaN"):
        tth.SupervisedTrainer().train(
            tth.Tth(inputs=3, outputs=2), [np.eye(3)], [np.array([[0, np.nan]] * 3)]
        )


def test_checkpoint_saved_in_python_loads_in_tth_predict(root, run_tth, tmp_path):
    inputs, targets = fig2(root)
    net = tth.Tth()
    tth.SupervisedTrainer().train(net, inputs, targets)
    model = tmp_path / "net.tth"
    net.save(model)
    assert model.read_bytes() == net.to_bytes()
    predicted = run_tth(
        ["predict", "--model", model, "--data", root / "examples/data/fig2.json"], tmp_path
    )
    ours = tth.SupervisedTrainer().evaluate(net, inputs, targets)
    np.testing.assert_allclose(predicted["outputs"][0], ours["outputs"][0], rtol=0, atol=TOL)
    assert predicted["wrong_steps"] == ours["wrong_steps"] == 0
    assert predicted["high_level_units"] == net.high_level_units
    # And back: the bytes reload bit for bit; damage is refused with the engine's message.
    assert tth.Tth.load(model) == net == tth.Tth.from_bytes(net.to_bytes())
    damaged = bytearray(net.to_bytes())
    damaged[-1] ^= 0xFF
    with pytest.raises(tth.CheckpointError, match="checksum"):
        tth.Tth.from_bytes(bytes(damaged))


def test_configuration_from_dict_toml_and_keywords_agree():
    text = 'inputs = 6\noutputs = 3\nlearning_rate = 0.25\n[growth]\nrule = { ratio = { theta = 1.0, epsilon = 0.1 } }\n'
    from_toml = tth.Tth(text)
    fields = {"inputs": 6, "outputs": 3, "learning_rate": 0.25,
              "growth": {"rule": {"ratio": {"theta": 1.0, "epsilon": 0.1}}}}
    assert tth.Tth(fields).config == from_toml.config
    assert tth.Tth(fields["growth"] and {"growth": fields["growth"]}, inputs=6, outputs=3,
                   learning_rate=0.25).config == from_toml.config
    with pytest.raises(tth.ConfigError, match="`growth.sigma` must be in"):
        tth.Tth(growth={"sigma": 2.0})
    with pytest.raises(tth.ConfigError, match="unknown field `learning_rat`"):
        tth.Tth({"learning_rat": 0.1})
    with pytest.raises(tth.ConfigError, match="configuration"):
        tth.Tth("learning_rate = [")


def test_arrays_in_and_out():
    net = tth.Tth()
    wide = np.zeros((4, 3))
    wide[0, 0] = 1.0
    out = net.step(wide[:, 0])  # a strided view is read as well as a contiguous array
    assert out.dtype == np.float64 and out.shape == (4,)
    net.learn_targets([1, 0, 0, 0])  # lists and integer values are converted
    net.reset()
    assert net.step(np.array([1, 0, 0, 0], dtype=np.int64))[0] == pytest.approx(0.5)
    np.testing.assert_array_equal(net.last_outputs, net.step(wide[:, 0]))
    assert net.weights.shape == (4, 4) and net.weights[0, 0] == pytest.approx(0.5)
    with pytest.raises(tth.InputError, match="input has 3 values, expected 4"):
        net.step([1, 0, 0])
    with pytest.raises(tth.InputError, match="non-finite"):
        net.step([np.nan, 0, 0, 0])


def test_divergence_is_an_exception_with_the_report():
    net = tth.Tth(inputs=2, outputs=1, learning_rate=50.0)
    xs = [np.array([[1.0, 1.0]] * 4)]
    ts = [np.array([[1.0]] * 4)]
    with pytest.raises(tth.DivergenceError, match="diverged at epoch") as caught:
        tth.SupervisedTrainer(max_epochs=50).train(net, xs, ts)
    assert caught.value.epoch >= 1 and caught.value.report["converged"] is False
