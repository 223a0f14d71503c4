"""Checks of the peers' own pieces (run with torch installed, not part of the project's tests):
`python -m pytest examples/python/peers`."""

import numpy as np
import pytest
import torch
from torch import nn

from fastcell import FastCell
from sequences import judge, loss_of, targets


@pytest.mark.parametrize("cell", [nn.GRU, nn.LSTM])
def test_the_numpy_step_is_torch_s_step(cell):
    torch.manual_seed(3)
    rnn, out = cell(6, 16, batch_first=True), nn.Linear(16, 4)
    x = torch.randn(1, 12, 6)
    with torch.no_grad():
        y, _ = rnn(x)
        want = out(y)[0].numpy()
    fast, state = FastCell(rnn, out), None
    state = fast.initial()
    for t in range(12):
        q, state = fast.step(x[0, t].numpy().astype(np.float64), state)
        np.testing.assert_allclose(q, want[t], atol=1e-5)


def test_the_criterion_is_the_project_s_top_k_with_ties_wrong():
    assert judge(np.array([0.1, 0.5, 0.2, 0.4]), [1, 3])
    assert not judge(np.array([0.1, 0.5, 0.45, 0.4]), [1, 3])
    assert not judge(np.array([0.4, 0.5, 0.2, 0.4]), [1, 3]), "a tie is wrong"
    assert judge(np.array([0.0, 1.0, 0.0]), [1])
    assert not judge(np.array([0.0, 1.0, 0.0]), [2])
    assert judge(np.array([0.3, 0.1]), [])


def test_targets_and_losses():
    seq = {"symbols": [0, 1, 2], "next": [1, 2, None], "legal": [[1, 5], [2], []]}
    t, learns = targets(seq, 7, legal_set=False)
    assert learns.tolist() == [True, True, False]
    assert t[0].tolist() == [0, 1, 0, 0, 0, 0, 0]
    t, _ = targets(seq, 7, legal_set=True)
    assert t[0].tolist() == [0, 1, 0, 0, 0, 1, 0]
    # Cross-entropy on a one-hot target is -log softmax of the symbol that came.
    scores = torch.zeros(3, 7)
    t, learns = targets(seq, 7, legal_set=False)
    assert loss_of(scores, t, learns, "ce").item() == pytest.approx(np.log(7))
    assert loss_of(scores, t, learns, "mse").item() == pytest.approx(0.25 * 6 + 0.25)


def test_the_side_by_side_plan_is_the_shipped_one_with_the_run_s_seeds_budget_and_rule():
    import tomllib
    from pathlib import Path

    import tth_sweep

    plan = tth_sweep.side_by_side_plan([3, 4, 5], 700, "paper")
    assert plan["seeds"] == [3, 4, 5] and plan["trial_rule"] == "paper"
    assert [l["name"] for l in plan["learners"]] == ["continual", "continual-robust", "q", "q-replay"]
    assert all(l["max_trials"] == 700 and l["start"] == "scratch" and not l["bootstrap"]
               for l in plan["learners"])
    tasks = plan["files"][0]["tasks"]
    assert [Path(t).name for t in tasks] == ["fig1.maze", "fig5.maze"]
    assert all(Path(t).is_absolute() and Path(t).is_file() for t in tasks)
    assert tomllib.loads(tth_sweep.plan_text(plan)) == plan
    shipped = tomllib.loads(tth_sweep.PLAN.read_text())
    assert shipped["trial_rule"] == "paper", "the rule is said in the plan, not left to a default"


def _record(name, seed, stages):
    return {"entry": {"learner": {"name": name}, "seed": seed}, "stages": stages,
            "trial_rule": "paper", "seconds": 0.0}


def _stage(solved_at, count, decisions):
    return {"solved_at": solved_at, "units": 2,
            "trials": {"count": count, "decisions": decisions, "endings": {"stop_rewarded": 1}}}


def test_the_sweep_s_records_become_phases_and_fig5_counts_only_after_fig1():
    import tth_sweep

    records = [
        _record("q", 2, [_stage(None, 50, 900), _stage(3, 3, 40)]),
        _record("q", 1, [_stage(10, 10, 120), _stage(0, 0, 0)]),
    ]
    runs = tth_sweep.phases_by_learner(records)["q"]
    assert [r["seed"] for r in runs] == [1, 2]
    assert runs[0]["fig1"]["trials"] == 10 and runs[0]["fig1"]["steps"] == 120
    assert runs[0]["fig5"]["trials"] == 0 and runs[0]["fig5"]["reached"]
    assert runs[1]["fig1"]["trials"] is None and runs[1]["fig1"]["steps"] == 900
    assert runs[1]["fig5"]["trials"] is None and not runs[1]["fig5"]["reached"]


def test_the_table_s_statistics_and_the_verdict():
    from drqn import nearest_rank, phase_summary, verdict

    assert nearest_rank([5, 1, 4, 2, 3, 6, 7, 8, 9, 10], 0.9) == 9
    assert nearest_rank([3], 0.9) == 3 and nearest_rank([], 0.9) is None
    runs = [{"fig1": {"trials": t, "steps": 10 * (t or 0)}} for t in (4, 2, None, 8)]
    s = phase_summary(runs, "fig1")
    assert (s["solved"], s["runs"], s["median_trials"], s["most_trials"]) == (3, 4, 4, 8)
    assert s["median_steps"] == 40
    full = {"solved": 4, "runs": 4, "median_trials": 10, "median_steps": 100}
    peer = {"solved": 4, "runs": 4, "median_trials": 100, "median_steps": 900}
    v = verdict({"tth a": full}, {"GRU": peer}, 5000)
    assert v["met"] and v["ratio_trials"] == 10 and v["ratio_steps"] == 9
    v = verdict({"tth a": full}, {"GRU": dict(peer, median_trials=99)}, 5000)
    assert not v["met"], "9.9 times is below the target"
    v = verdict({"tth a": dict(full, solved=3)}, {"GRU": peer}, 5000)
    assert not v["met"], "a tth learner must solve every run"
    zero = dict(full, median_trials=0, median_steps=0)
    assert not verdict({"tth a": zero}, {"GRU": dict(peer, median_trials=0)}, 5000)["met"], "a tie"
    assert verdict({"tth a": zero}, {"GRU": dict(peer, median_trials=1)}, 5000)["met"]


def test_from_scratch_reads_seed_ranges_and_refuses_others():
    import argparse

    from from_scratch import seed_range

    assert seed_range("1-20") == list(range(1, 21))
    assert seed_range("7") == [7]
    from from_scratch import seed_text

    assert seed_text([1, 2, 3, 5, 7, 8]) == "1-3, 5, 7-8" and seed_text([4]) == "4"
    for bad in ("20-1", "a-3", "-3", "1-"):
        with pytest.raises(argparse.ArgumentTypeError):
            seed_range(bad)


def test_from_scratch_s_peers_are_drqn_s_defaults_with_the_run_s_budget():
    import argparse

    from from_scratch import peer_args

    s = peer_args(argparse.Namespace(max_trials=700, workers=2))
    assert (s.trial_rule, s.max_trials, s.hidden, s.workers) == ("paper", 700, 16, 2)
    assert (s.epsilon, s.lr, s.batch, s.capacity, s.target_every) == (0.1, 1e-3, 16, 1000, 20)


def test_from_scratch_s_table_is_on_the_seeds_every_learner_finished(capsys):
    from from_scratch import print_table

    def run(seed, t1, t5):
        return {"seed": seed, "fig1": {"trials": t1, "steps": 10 * (t1 or 0)},
                "fig5": {"trials": t5, "steps": 10 * (t5 or 0)}}

    report = {"max_trials": 5000, "provenance": {"torch": "x"}, "models": {
        "tth a": [run(1, 2, 0), run(2, 4, 1), run(3, 3, 0)],
        "GRU-16 recurrent Q-network": [run(1, 40, 0), run(2, 60, None)],
    }}
    v = print_table(report)
    out = capsys.readouterr().out
    assert "Seeds 1-2 (2 seeds every learner finished)" in out
    assert "| tth a | 2 of 2 | 3 | 30 | 2 of 2 | 0.5 | 5 |" in out
    assert "| GRU-16 recurrent Q-network | 2 of 2 | 50 | 500 | 1 of 2 | 0 | 0 |" in out
    assert v["fig1"]["met"] and v["fig1"]["ratio_trials"] == 50 / 3
    assert not v["fig5"]["met"]


def test_from_scratch_joins_reports_by_seed():
    from from_scratch import joined

    a = {"max_trials": 5000, "models": {"tth a": [{"seed": 1}, {"seed": 2}], "GRU": [{"seed": 1}]}}
    b = {"max_trials": 5000, "models": {"tth a": [{"seed": 2, "other": 1}], "GRU": [{"seed": 3}, {"seed": 2}]}}
    j = joined([a, b])
    assert j["models"]["tth a"] == [{"seed": 1}, {"seed": 2}], "a seed in both is the first's"
    assert [r["seed"] for r in j["models"]["GRU"]] == [1, 2, 3]
    with pytest.raises(SystemExit):
        joined([a, dict(b, max_trials=10)])
