"""Gymnasium environments over the Rust tasks, registered on import.

- ``tth.gym.PathTask-v0``: the decision-level task (the maze reduced to its decision points;
  the right action goes on, any other ends the episode without reward, ``stop`` at the goal
  earns 1). Options: ``task`` (a task JSON file or a maze file) or ``task_text`` (its text);
  the paper's Fig. 1 task by default.
- ``tth.gym.KheperaMaze-v0``: the simulated Khepera robot; an action is one of the four
  behaviours run to the next decision point. Options: ``maze`` (a maze file) or ``maze_text``;
  ``noise`` (motor and sensor noise, on), ``senses`` (a senses file of ``tth perception
  --out``; by default the ones built into ``tth``, trained with seed 1 on generated mazes,
  never the maze used), ``max_decisions`` (the trial rule's: 100 under ``paper``, 20 under ``no-progress``; then the
  episode is truncated). The
  paper's Fig. 1 maze by default.

Both take ``trial_rule``: ``"paper"`` (a trial ends when the robot chooses ``stop``, rewarded
only inside the goal area, on a collision, or when its decision or time budget runs out, which
is a truncation; a wrong turn is lived through; the path task then runs on the maze's grid and
needs a maze, not a task file) or ``"no-progress"`` (not the paper's: a behaviour that makes no
progress ends the trial; the path task as above). The default is the library's
(``tth_adapters::TrialRule::DEFAULT``). ``env.spec.max_episode_steps`` is the decision budget;
``max_time_steps`` the time budget in control steps of 100 ms. At the end of an episode
``info["ending"]`` says how it ended (``stop_rewarded``, ``stop_outside_goal``, ``collision``,
``decision_budget``, ``time_budget``, ``no_progress``; the path task under ``no-progress``:
``off_path`` for a wrong action).

Observations are the one-hot light configuration the robot perceives (``no_light``,
``light_right``, ``light_left``, ``light_ahead``; all zero after a wrong action ends a path
task), float32 in ``[0, 1]``. Actions: ``move_forward``, ``turn_left``, ``turn_right``,
``stop``. ``reset(seed=s)`` seeds the episode (the simulator's noise); ``options={"start": k}``
picks a start state.
"""

from __future__ import annotations

import dataclasses
import os
from typing import Any, Optional

import gymnasium
import numpy as np
from gymnasium import spaces

from ._tth import Env as _Core

__all__ = ["KheperaMaze", "PathTask"]


def _source(path: Optional[os.PathLike | str], text: Optional[str], what: str):
    """(name, bytes) of a file or a text given as an option, or (None, None) for the default."""
    if path is not None and text is not None:
        raise ValueError(f"give {what} or {what}_text, not both")
    if path is not None:
        with open(path, "rb") as f:
            return os.fspath(path), f.read()
    if text is not None:
        return f"{what}_text", text.encode("utf-8")
    return None, None


class _TthEnv(gymnasium.Env):
    """The Gymnasium face of a Rust environment core."""

    metadata = {"render_modes": []}

    def __init__(self, core: _Core):
        self._core = core
        self.observation_space = spaces.Box(
            low=0.0, high=1.0, shape=(core.observation_size,), dtype=np.float32
        )
        self.action_space = spaces.Discrete(core.actions)
        self.action_names = tuple(core.action_names)
        self.observation_names = tuple(core.observation_names)
        self.trial_rule = core.trial_rule
        self.max_decisions = core.max_decisions
        self.max_time_steps = core.max_time_steps
        self._decisions = 0
        self._spec = None

    @property
    def spec(self):
        return self._spec

    @spec.setter
    def spec(self, value):
        # ``gymnasium.make`` sets the spec after construction; the decision budget is the
        # environment's own (it truncates there itself), so it is the spec's budget too.
        if value is not None and value.max_episode_steps is None:
            value = dataclasses.replace(value, max_episode_steps=self.max_decisions)
        self._spec = value

    def _info(self, obs: np.ndarray) -> dict[str, Any]:
        seen = obs.any()
        sensation = self.observation_names[int(obs.argmax())] if seen else None
        info = {"decisions": self._decisions, "sensation": sensation}
        ending = self._core.ending
        if ending is not None:
            info["ending"] = ending
        return info

    def reset(self, *, seed: Optional[int] = None, options: Optional[dict] = None):
        super().reset(seed=seed)
        start = int((options or {}).get("start", 0))
        # The Rust episode's seed comes from the seeded generator, so that `reset()` after
        # `reset(seed=s)` goes on deterministically.
        episode_seed = int(self.np_random.integers(0, 2**63))
        obs = self._core.reset(episode_seed, start)
        self._decisions = 0
        return obs.astype(np.float32), self._info(obs)

    def step(self, action):
        obs, reward, terminated, truncated = self._core.step(int(action))
        self._decisions += 1
        return obs.astype(np.float32), float(reward), terminated, truncated, self._info(obs)


class PathTask(_TthEnv):
    """The decision-level path task (``tth.gym.PathTask-v0``)."""

    def __init__(
        self,
        task: Optional[os.PathLike | str] = None,
        task_text: Optional[str] = None,
        trial_rule: Optional[str] = None,
    ):
        name, data = _source(task, task_text, "task")
        super().__init__(_Core.path_task(name, data, trial_rule))
        self.task_name = self._core.name

    def demonstration(self) -> tuple[np.ndarray, np.ndarray]:
        """The teacher's path: one-hot sensations and one-hot right actions (steps by 4 each)."""
        return self._core.demonstration()


class KheperaMaze(_TthEnv):
    """The simulated Khepera robot in a maze (``tth.gym.KheperaMaze-v0``)."""

    def __init__(
        self,
        maze: Optional[os.PathLike | str] = None,
        maze_text: Optional[str] = None,
        noise: bool = True,
        senses: Optional[os.PathLike | str] = None,
        max_decisions: Optional[int] = None,
        trial_rule: Optional[str] = None,
    ):
        name, data = _source(maze, maze_text, "maze")
        senses_name, senses_data = _source(senses, None, "senses")
        super().__init__(
            _Core.khepera(
                name, data, noise, senses_name, senses_data, max_decisions, trial_rule
            )
        )
        self.maze_name = self._core.name


def _register() -> None:
    for env_id, entry in (
        ("tth.gym.PathTask-v0", PathTask),
        ("tth.gym.KheperaMaze-v0", KheperaMaze),
    ):
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=entry)


_register()
