"""The recurrent Q-network learner of ``drqn.py``: a GRU or LSTM over the observation and the
previous action, acting through a numpy copy of its step, learning by whole-episode replay.

What is done once rather than per step or per update (the protocol is ``drqn.py``'s, unchanged):
an episode's input rows are written into one array as it runs, not built row by row; a stored
episode is kept as tensors, so that a replayed batch is padded by one call; and a greedy check
that has already failed stops there (``stop_on_reward``) instead of running to the
environment's cap, since it learns nothing and only its verdict is used.
"""

from __future__ import annotations

import copy

import numpy as np
import torch
from torch import nn
from torch.nn.utils.rnn import pad_sequence

from fastcell import FastCell

CELLS = {"gru": nn.GRU, "lstm": nn.LSTM}


class QNet(nn.Module):
    def __init__(self, cell: str, observations: int, actions: int, hidden: int):
        super().__init__()
        self.rnn = CELLS[cell](observations + actions, hidden, batch_first=True)
        self.out = nn.Linear(hidden, actions)

    def forward(self, x, state=None):
        y, state = self.rnn(x, state)
        return self.out(y), state


class Episode:
    """One stored episode: its input rows (one more than its actions), actions, rewards."""

    __slots__ = ("rows", "actions", "rewards", "terminated", "length")

    def __init__(self, rows: np.ndarray, actions: np.ndarray, rewards: np.ndarray, terminated: bool):
        self.rows = torch.from_numpy(np.ascontiguousarray(rows, dtype=np.float32))
        self.actions = torch.from_numpy(np.ascontiguousarray(actions, dtype=np.int64))
        self.rewards = torch.from_numpy(np.ascontiguousarray(rewards, dtype=np.float32))
        self.terminated = bool(terminated)
        self.length = len(actions)


def padded(batch: list[Episode]):
    """A replayed batch as tensors padded with zeros past each episode's end: inputs (one row
    more than the steps), actions, rewards, the mask of real steps, and where to bootstrap
    (every real step but a terminal episode's last; a truncated one's last keeps it)."""
    lengths = torch.tensor([e.length for e in batch])
    longest = int(lengths.max())
    x = pad_sequence([e.rows for e in batch], batch_first=True)
    a = pad_sequence([e.actions for e in batch], batch_first=True)
    r = pad_sequence([e.rewards for e in batch], batch_first=True)
    mask = (torch.arange(longest).unsqueeze(0) < lengths.unsqueeze(1)).to(torch.float32)
    cont = mask.clone()
    ends = [i for i, e in enumerate(batch) if e.terminated]
    if ends:
        cont[ends, lengths[ends] - 1] = 0.0
    return x, a, r, mask, cont


class Drqn:
    """The recurrent Q-network learner with whole-episode replay."""

    def __init__(self, cell, observations, actions, args, gamma, seed):
        torch.manual_seed(seed)
        self.rng = np.random.Generator(np.random.PCG64(seed))
        self.net = QNet(cell, observations, actions, args.hidden)
        self.target = copy.deepcopy(self.net)
        self.opt = torch.optim.Adam(self.net.parameters(), lr=args.lr)
        self.actions, self.obs_size = actions, observations
        self.args, self.gamma = args, gamma
        self.fast = FastCell(self.net.rnn, self.net.out)
        self.memory: list[Episode] = []
        self.episodes = 0

    def run(self, env, explore: bool, seed: int, start: int, cap: int, stop_on_reward: bool = False):
        """One episode of at most `cap` steps; returns (reward sum, steps, rows, actions,
        rewards, terminated). `stop_on_reward`: end at the first non-zero reward too."""
        obs, _ = env.reset(seed=seed, options={"start": start})
        state = self.fast.initial()
        k = self.obs_size
        # Rows in float64, the numpy step's precision; the one-hot values are exact in both.
        rows = np.zeros((cap + 1, k + self.actions))
        rows[0, :k] = obs
        actions = np.zeros(cap, dtype=np.int64)
        rewards: list[float] = []
        terminated = False
        step, rng, epsilon, n_actions = self.fast.step, self.rng, self.args.epsilon, self.actions
        for t in range(cap):
            q, state = step(rows[t], state)
            if explore and rng.random() < epsilon:
                a = int(rng.integers(n_actions))
            else:
                a = int(q.argmax())
            obs, r, terminated, truncated, _ = env.step(a)
            actions[t] = a
            rewards.append(float(r))
            rows[t + 1, :k] = obs
            rows[t + 1, k + a] = 1.0
            if terminated or truncated or (stop_on_reward and r != 0):
                break
        n = len(rewards)
        return (sum(rewards), n, rows[: n + 1].astype(np.float32), actions[:n],
                np.array(rewards, dtype=np.float32), terminated)

    def batch(self) -> list[Episode]:
        """The stored episodes replayed after this one (drawn with replacement)."""
        picks = self.rng.integers(len(self.memory), size=min(self.args.batch, len(self.memory)))
        return [self.memory[int(i)] for i in picks]

    def remember_and_learn(self, rows, actions, rewards, terminated):
        self.memory.append(Episode(rows, actions, rewards, terminated))
        if len(self.memory) > self.args.capacity:
            self.memory.pop(0)
        self.episodes += 1
        x, a, r, mask, cont = padded(self.batch())
        q, _ = self.net(x)
        with torch.no_grad():
            q_next, _ = self.target(x)
            y = r + self.gamma * cont * q_next[:, 1:].max(dim=2).values
        chosen = q[:, :-1].gather(2, a.unsqueeze(2)).squeeze(2)
        loss = (nn.functional.smooth_l1_loss(chosen, y, reduction="none") * mask).sum() / mask.sum()
        self.opt.zero_grad()
        loss.backward()
        self.opt.step()
        if not torch.isfinite(loss):
            raise FloatingPointError("the recurrent Q-network diverged (loss not finite)")
        self.fast = FastCell(self.net.rnn, self.net.out)
        if self.episodes % self.args.target_every == 0:
            self.target.load_state_dict(self.net.state_dict())
