"""Checks of the peers' own pieces (skipped without torch; not part of the project's tests):
`python -m pytest examples/python/peers`."""

import numpy as np
import pytest

# The peers' own requirements: without torch these checks are skipped, not failed.
torch = pytest.importorskip("torch")
from torch import nn  # noqa: E402

from fastcell import FastCell  # noqa: E402
from sequences import judge, loss_of, targets  # noqa: E402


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


def test_the_relearning_rule_wants_an_event_paired_with_a_new_action():
    from relearning_pair import new_pairings

    def demo(*pairs):
        return [{"sensation": s, "action": a} for s, a in pairs]

    fig1 = demo(("no_light", "move_forward"), ("light_left", "turn_right"), ("no_light", "turn_right"),
                ("light_left", "turn_right"), ("light_right", "turn_left"), ("no_light", "turn_left"),
                ("light_ahead", "stop"))
    # Fig. 5: one more left turn on no light, which Fig. 1 already makes: nothing new to learn.
    fig5 = fig1[:6] + demo(("no_light", "turn_left"), ("light_ahead", "stop"))
    assert new_pairings(fig1, fig5) == []
    corners = demo(("no_light", "move_forward"), ("light_right", "turn_left"), ("no_light", "turn_right"),
                   ("light_ahead", "stop"))
    moved = demo(("no_light", "move_forward"), ("no_light", "turn_left"), ("no_light", "turn_left"),
                 ("no_light", "turn_right"), ("no_light", "turn_right"), ("light_ahead", "stop"))
    assert new_pairings(corners, moved) == [("no_light", "turn_left")]


def test_the_relearning_plan_is_one_generated_pair_under_the_papers_rule(tmp_path):
    import tomllib

    import tth_sweep
    from common import REPO

    source = REPO / "plans" / "peers_relearning.toml"
    plan = tth_sweep.side_by_side_plan([1, 2], 300, "paper", source)
    assert plan["trial_rule"] == "paper" and plan["seeds"] == [1, 2]
    assert plan["generated"] == [{"kinds": ["corners"], "events": [4], "seeds": [1], "changes": ["wall"]}]
    assert [l["name"] for l in plan["learners"]] == ["continual", "continual-robust", "q", "q-replay"]
    assert all(l["max_trials"] == 300 for l in plan["learners"])
    assert tomllib.loads(tth_sweep.plan_text(plan)) == plan
    with pytest.raises(SystemExit):
        tth_sweep.task_files({**plan, "generated": [dict(plan["generated"][0], kinds=["corners", "mixed"])]}, tmp_path)
    with pytest.raises(SystemExit):
        tth_sweep.task_files({**plan, "files": [{"tasks": ["a.maze", "b.maze"]}]}, tmp_path)


def test_the_peers_get_the_sweeps_generated_pair(tmp_path):
    from common import REPO, tth_binary
    import tth_sweep
    from from_scratch import maze_name

    if not (REPO / "target" / "release" / "tth").is_file() and "TTH_BIN" not in __import__("os").environ:
        pytest.skip("no tth binary built")
    tth_binary()
    plan = tth_sweep.side_by_side_plan([1], 10, "paper", REPO / "plans" / "peers_relearning.toml")
    files = tth_sweep.task_files(plan, tmp_path)
    assert [maze_name(f) for f in files] == ["corners-4e-s1", "corners-4e-s1-wall-moved"]


def test_from_scratch_names_its_tasks_and_joins_only_the_same_pair():
    from from_scratch import joined, task_names, titles

    assert task_names({}) == ("Fig. 1", "Fig. 5"), "a report from before reports named their tasks"
    assert task_names({"tasks": ["fig1", "fig5"]}) == ("Fig. 1", "Fig. 5")
    pair = {"tasks": ["corners-4e-s1", "corners-4e-s1-wall-moved"]}
    assert titles(pair)["fig5"].startswith("corners-4e-s1-wall-moved after corners-4e-s1")
    a = {"max_trials": 50, "models": {}}
    with pytest.raises(SystemExit):
        joined([a, {**a, **pair}])


class _FakeLearner:
    """Greedy paths and trials from scripts: (solved, tied decisions) per check."""

    def __init__(self, checks, diverge_at=None):
        self.checks, self.diverge_at, self.trials = list(checks), diverge_at, 0

    def greedy(self, env, seed=0):
        solved, tied = self.checks.pop(0)
        return {"solved": solved, "tied_decisions": tied}

    def trial(self, env, number, seed):
        import tth

        if number == self.diverge_at:
            raise tth.DivergenceError("diverged")
        return {"step_count": 3, "solved": False}


def test_a_tied_greedy_path_is_luck_not_a_solution_and_divergence_stops_a_run():
    from drqn import tth_phase

    # Before the first trial, then after trials 1, 2, 3: the first goal reached through ties.
    learner = _FakeLearner([(False, 0), (True, 2), (False, 1), (True, 0)])
    assert tth_phase(learner, None, False, 10, 1) == (3, 9, None, 1)
    learner = _FakeLearner([(False, 0), (True, 1), (False, 0)], diverge_at=3)
    assert tth_phase(learner, None, False, 10, 1) == (None, 6, 3, 1)


def test_the_t_maze_table_prints_a_median_halfway_between_two_runs_unrounded(capsys):
    import argparse

    from drqn import print_runs

    def run(seed, trials, steps, units):
        return {"seed": seed, "trials": trials, "steps": steps, "units": units,
                "height": None if units is None else 4}

    report = {"seeds": [1, 2, 3, 4], "provenance": {"torch": "x"}, "models": {
        "tth": [run(1, 10, 101, 13), run(2, 11, 200, 14), run(3, 20, 301, 12), run(4, 30, 400, 18)],
        "LSTM-32 recurrent Q-network": [run(1, 5, 50, None), run(2, None, 500_034, None),
                                        run(3, 7, 70, None), run(4, 9, 90, None)],
    }}
    print_runs(report, argparse.Namespace(task="tmaze", length=40, max_steps=500_000, trial_rule=None))
    out = capsys.readouterr().out
    assert "| tth | 4 of 4 | 15.5 | 250.5 | 101, 200, 301, 400 | 13.5 (12-18) | 4 |" in out
    assert ("| LSTM-32 recurrent Q-network | 3 of 4 | 7 | 70 | 50, 500,034 (not solved), 70, 90 | - | - |"
            in out)
