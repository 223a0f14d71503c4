"""The learners through Python: the paper's three phases on the decision-level path task (the
`no-progress` rule's, named), driven from Python with the bindings, give the numbers
`tth paper --env abstract --trial-rule no-progress --preset paper` prints (the paper's preset;
the default is the standard one)."""

import numpy as np
import gymnasium

import tth

TOL = 1e-12
UTILITIES_GROWTH = {"rule": {"difference": {"theta": 0.01}}}  # the paper's (Preset::PaperUtilities)


GAMMA = 0.91  # the paper's discount (QConfig's default)


def td_error(path, gamma):
    """The largest temporal-difference error of a greedy path's chosen actions: each against its
    reward plus gamma times the best utility of the next decision (its reward alone at the last)."""
    rows = path["rows"]
    worst = 0.0
    for t, row in enumerate(rows):
        following = max(rows[t + 1]["outputs"]) if t + 1 < len(rows) else 0.0
        worst = max(worst, abs(row["reward"] + gamma * following - row["outputs"][row["action"]]))
    return worst


def phases_in_python(seed, changed_task):
    fig1 = gymnasium.make("tth.gym.PathTask-v0", trial_rule="no-progress")
    fig5 = gymnasium.make("tth.gym.PathTask-v0", task=changed_task, trial_rule="no-progress")
    # Imitation: the teacher's events through the supervised trainer (at most 30 epochs).
    net = tth.Tth()
    inputs, targets = fig1.unwrapped.demonstration()
    imitation = tth.SupervisedTrainer(max_epochs=30).train(net, [inputs], [targets])
    net.set_growth(UTILITIES_GROWTH)
    # Bootstrapping: greedy Q-learning until the greedy path after a trial solves the task with
    # every chosen utility within 0.01 of its Q-learning target (judged without learning).
    q = tth.QLearner(net, seed=seed, exploration="greedy")
    for bootstrap in range(1, 101):
        q.trial(fig1, number=bootstrap)
        path = q.greedy(fig1)
        if path["solved"] and td_error(path, GAMMA) < 0.01:
            break
    after_bootstrap = q.greedy(fig1)
    # Adaptation to Fig. 5 by the continual learner.
    c = tth.ContinualLearner(q.network, seed=seed)
    for adaptation in range(1, 501):
        r = c.trial(fig5, number=adaptation)
        if r["solved"] and c.greedy(fig5)["solved"]:
            break
    return imitation, bootstrap, after_bootstrap, adaptation, c.greedy(fig5), c.greedy(fig1)


def test_three_phases_equal_tth_paper_abstract(root, run_tth, tmp_path):
    for seed in (1, 2):
        paper = run_tth(
            ["paper", "--env", "abstract", "--trial-rule", "no-progress", "--preset", "paper"]
            + ["--seed", seed],
            tmp_path,
        )
        imitation, boot, boot_path, adapt, adapt_path, original = phases_in_python(seed, root / "data" / "tasks" / "fig5.json")
        assert imitation["epochs"] == paper["imitation"]["epochs"]
        assert imitation["high_level_units"] == paper["imitation"]["high_level_units"]
        assert boot == paper["bootstrap"]["trials"]
        assert adapt == paper["adaptation"]["trials"]
        for path, phase in ((boot_path, "bootstrap"), (adapt_path, "adaptation")):
            assert path["solved"]
            outputs = np.array([row["outputs"] for row in path["rows"]])
            np.testing.assert_allclose(outputs, paper[phase]["outputs"], rtol=0, atol=TOL)
        assert original["solved"] == paper["adaptation"]["solves_original"] is True


def test_learners_refuse_what_does_not_fit():
    import pytest

    with pytest.raises(tth.InputError, match="the network has 3 inputs, the environment 4"):
        tth.QLearner(tth.Tth(inputs=3, outputs=4)).trial(gymnasium.make("tth.gym.PathTask-v0"))
    with pytest.raises(tth.ConfigError, match="min_probability"):
        tth.ContinualLearner(tth.Tth(), min_probability=0.5)
    with pytest.raises(tth.EnvError, match="not an environment of this package"):
        tth.QLearner(tth.Tth()).trial(object())
