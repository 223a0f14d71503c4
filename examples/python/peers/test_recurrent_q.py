"""Checks of the recurrent Q-network learner's shortcuts (skipped without torch, Gymnasium or
the tth package): `python -m pytest examples/python/peers`."""

import argparse

import numpy as np
import pytest

torch = pytest.importorskip("torch")
gymnasium = pytest.importorskip("gymnasium")
pytest.importorskip("tth")

from drqn import greedy_solves, parser  # noqa: E402
from recurrent_q import Drqn, Episode, padded  # noqa: E402

NORTH, EAST, SOUTH, WEST = range(4)


def test_a_replayed_batch_is_padded_masked_and_bootstrapped_as_stored():
    rows = lambda n, v: np.full((n + 1, 3), v, dtype=np.float32)  # noqa: E731
    short = Episode(rows(2, 1.0), np.array([1, 2]), np.array([0.0, 4.0]), terminated=True)
    cut = Episode(rows(3, 2.0), np.array([3, 0, 1]), np.array([0.0, -0.1, 0.0]), terminated=False)
    x, a, r, mask, cont = padded([short, cut, short])
    assert x.shape == (3, 4, 3) and x.dtype == torch.float32
    assert x[0, :3].eq(1.0).all() and x[0, 3].eq(0.0).all() and x[1].eq(2.0).all()
    assert a.tolist() == [[1, 2, 0], [3, 0, 1], [1, 2, 0]]
    assert r[1].tolist() == pytest.approx([0.0, -0.1, 0.0]) and r[0, 2].item() == 0.0
    assert mask.tolist() == [[1, 1, 0], [1, 1, 1], [1, 1, 0]]
    # No bootstrap after a terminal step; a truncated episode's last step keeps its bootstrap.
    assert cont.tolist() == [[1, 0, 0], [1, 1, 1], [1, 0, 0]]


class Scripted:
    """A stand-in for the numpy step: east along the corridor, then `turn(signal)` at the
    junction; `first` replaces the first move."""

    def __init__(self, turn, first=EAST):
        self.turn, self.first = turn, first

    def initial(self):
        return {"signal": None, "t": 0}

    def step(self, row, state):
        obs = int(np.argmax(row[:4]))
        signal = state["signal"] if state["signal"] is not None else obs
        move = self.first if state["t"] == 0 else EAST
        if obs == 3:
            move = self.turn(signal)
        q = np.zeros(4)
        q[move] = 1.0
        return q, {"signal": signal, "t": state["t"] + 1}


def full_verdict(learner, env, length, check):
    """The check as it was before it was cut short: both starts run to the environment's cap."""
    for start in (0, 1):
        ret, steps, *_ = learner.run(env, False, check, start, env.spec.max_episode_steps)
        if not (ret == 4.0 and steps == length + 1):
            return False
    return True


@pytest.mark.parametrize("length", [1, 3, 10])
def test_the_t_maze_check_cut_short_gives_the_full_check_s_verdict(length):
    args = parser().parse_args(["tmaze", "--length", str(length)])
    env = gymnasium.make("tth.gym.TMaze-v0", length=length)
    learner = Drqn("lstm", 4, 4, args, 0.98, seed=1)
    policies = {
        "optimal": (Scripted(lambda s: NORTH if s == 0 else SOUTH), True),
        "always north": (Scripted(lambda s: NORTH), False),
        "the wrong arms": (Scripted(lambda s: SOUTH if s == 0 else NORTH), False),
        "a bump first": (Scripted(lambda s: NORTH if s == 0 else SOUTH, first=WEST), False),
        "into the junction's wall": (Scripted(lambda s: EAST), False),
    }
    for name, (policy, optimal) in policies.items():
        learner.fast = policy
        assert greedy_solves(learner, env, "tmaze", args, 7) is optimal, name
        assert full_verdict(learner, env, length, 7) is optimal, name


def test_an_untrained_network_s_check_agrees_with_the_full_check():
    args = parser().parse_args(["tmaze", "--length", "2"])
    env = gymnasium.make("tth.gym.TMaze-v0", length=2)
    verdicts = []
    for seed in range(1, 41):
        learner = Drqn("lstm", 4, 4, args, 0.98, seed=seed)
        cut = greedy_solves(learner, env, "tmaze", args, seed)
        assert cut is full_verdict(learner, env, 2, seed), seed
        verdicts.append(cut)
    assert not all(verdicts)


def test_an_episode_s_rows_are_the_observation_and_the_previous_action():
    args = argparse.Namespace(epsilon=0.1, hidden=8, lr=1e-3, batch=2, capacity=5, target_every=2)
    env = gymnasium.make("tth.gym.TMaze-v0", length=3)
    learner = Drqn("gru", 4, 4, args, 0.98, seed=3)
    ret, n, rows, actions, rewards, terminated = learner.run(env, True, 5, 1, 16)
    assert rows.shape == (n + 1, 8) and rows.dtype == np.float32 and len(actions) == len(rewards) == n
    assert rows[0].tolist() == [0, 1, 0, 0, 0, 0, 0, 0], "start down, no previous action"
    for t in range(n):
        assert rows[t + 1, 4:].tolist() == np.eye(4)[actions[t]].tolist()
        assert rows[t + 1, :4].sum() == 1.0
    assert ret == pytest.approx(float(rewards.sum())) and (terminated or n == 16)
    learner.remember_and_learn(rows, actions, rewards, terminated)
    assert learner.episodes == 1 and len(learner.memory) == 1
