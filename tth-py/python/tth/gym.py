"""Gymnasium environments over the Rust tasks, registered on import.

- ``tth.gym.PathTask-v0``: the maze without the simulator. Under the paper's trial rule (the
  default) it is the maze's grid: each behaviour a move to the next decision point, a wrong
  turn lived through, ``stop`` in the goal earning 1. Under ``"no-progress"`` it is the
  decision-level task (the maze reduced to its decision points; the right action goes on, any
  other ends the episode without reward). Options: ``task`` (a maze file; under
  ``no-progress`` a task JSON file too) or ``task_text`` (its text); the paper's Fig. 1 by
  default. Nothing in it is random: ``reset(seed=...)`` is accepted and changes nothing.
- ``tth.gym.KheperaMaze-v0``: the simulated Khepera robot; an action is one of the four
  behaviours run to the next decision point. Options: ``maze`` (a maze file) or ``maze_text``;
  ``noise`` (motor and sensor noise, on), ``senses`` (a senses file of ``tth perception
  --out``; by default the ones built into ``tth``, trained with seed 1 on generated mazes,
  never the maze used), ``max_decisions`` (the trial rule's: 100 under ``paper``, 20 under
  ``no-progress``; then the episode is truncated). The paper's Fig. 1 maze by default.
  ``reset(seed=...)`` seeds the simulator's noise.
- ``tth.gym.CheeseMaze-v0``: McCallum's cheese maze (ten start cells, drawn uniformly from
  the seed unless ``options={"start": k}``; reward 1 at the cheese; 100 decisions).
- ``tth.gym.TMaze-v0``: Bakker's T-maze, ``length=N`` (10 by default, 1 to 1,000): two start
  states (the signal up or down, drawn from the seed); ``4 (N + 1)`` decisions.
- ``tth.gym.Tiger-v0``: the Tiger problem: two start states (the tiger behind the left or the
  right door, drawn from the seed), what is heard drawn from the seed; 50 decisions.

Every environment registers ``max_episode_steps`` (the decisions after which its own core
truncates: Gymnasium's ``TimeLimit`` and the task agree), has its number of start states as
``env.unwrapped.start_states`` (``options={"start": k}`` picks one, ``0 <= k <
start_states``), puts ``is_success`` (the episode ended in the task's goal: the path's end, the
cheese, the right arm, the treasure) and ``sensation`` (the name of what is observed) in
``info``, and at the end of an episode returns the last real observation (the decision point
where the agent went wrong, never all zeros).

The path task and the robot take ``trial_rule``: ``"paper"`` (a trial ends when the robot
chooses ``stop``, rewarded only inside the goal area, on a collision, or when its decision or
time budget runs out, which is a truncation; a wrong turn is lived through; the path task then
runs on the maze's grid and needs a maze, not a task file) or ``"no-progress"`` (not the
paper's: a behaviour that makes no progress ends the trial; the path task as above). The
default is the library's (``tth_maze::TrialRule::DEFAULT``); ``env.unwrapped.trial_rule``
says which, ``max_time_steps`` the time budget in control steps of 100 ms. At the end of an
episode ``info["ending"]`` says how it ended (``stop_rewarded``, ``stop_outside_goal``,
``collision``, ``decision_budget``, ``time_budget``, ``no_progress``; the path task under
``no-progress``: ``off_path`` for a wrong action).

Observations are one-hot, float32 in ``[0, 1]``; their names are
``env.unwrapped.observation_names``, the actions' ``env.unwrapped.action_names``. An action is
an integer (a Python or numpy integer): ``1.7``, ``"1"`` or ``True`` raise
:class:`tth.ArgumentError`.
"""

from __future__ import annotations

import os
from typing import Any, Callable, Optional, Union

import gymnasium
import numpy as np
from gymnasium import spaces

from . import _tth
from ._tth import ArgumentError, EnvError
from ._tth import Env as _Core

__all__ = ["CheeseMaze", "KheperaMaze", "PathTask", "TMaze", "Tiger"]

PathArg = Union[str, "os.PathLike[str]"]

#: The decisions an episode of the path task may take before Gymnasium truncates it: the
#: learners' own default (``QLearner(max_steps=100)``); the task ends itself far sooner.
PATH_TASK_STEPS = 100


def _source(path: Any, text: Any, what: str) -> tuple[Optional[str], Optional[bytes]]:
    """(name, bytes) of a file or a text given as an option, or (None, None) for the default.

    Files are read by the package's reader (regular files of at most 64 MiB)."""
    if path is not None and text is not None:
        raise ArgumentError(f"give {what} or {what}_text, not both")
    if path is not None:
        if not isinstance(path, (str, os.PathLike)):
            raise ArgumentError(
                f"{what}: a path must be a str or an os.PathLike, not {type(path).__name__}"
            )
        return os.fspath(path), _tth.read_input(path)
    if text is not None:
        if not isinstance(text, str):
            raise ArgumentError(f"{what}_text must be a str, not {type(text).__name__}")
        return f"{what}_text", text.encode("utf-8")
    return None, None


def _integer(value: Any, what: str) -> int:
    """An integer option (a Python or numpy integer, never a bool)."""
    if isinstance(value, (bool, np.bool_)) or not isinstance(value, (int, np.integer)):
        raise ArgumentError(f"{what} must be an integer, not {type(value).__name__}")
    return int(value)


def _flag(value: Any, what: str) -> bool:
    if not isinstance(value, (bool, np.bool_)):
        raise ArgumentError(f"{what} must be a bool, not {type(value).__name__}")
    return bool(value)


def _optional_count(value: Any, what: str) -> Optional[int]:
    return None if value is None else _integer(value, what)


def _rule(value: Any) -> Optional[str]:
    if value is not None and not isinstance(value, str):
        raise ArgumentError(f"trial_rule must be a str, not {type(value).__name__}")
    return value


class _TthEnv(gymnasium.Env):
    """The Gymnasium face of a Rust environment core.

    ``random_start``: whether a reset without ``options={"start": k}`` draws its start state
    from the seeded generator (the hidden-state tasks, whose start is part of the problem) or
    takes start 0 (the path task and the robot, whose start is the maze's)."""

    metadata: dict[str, Any] = {"render_modes": []}

    def __init__(self, core: _Core, random_start: bool = False):
        self._core = core
        self._random_start = random_start
        self.observation_space = spaces.Box(
            low=0.0, high=1.0, shape=(core.observation_size,), dtype=np.float32
        )
        self.action_space = spaces.Discrete(core.actions)
        self.action_names: tuple[str, ...] = tuple(core.action_names)
        self.observation_names: tuple[str, ...] = tuple(core.observation_names)
        #: How many start states ``options={"start": k}`` may pick from.
        self.start_states: int = core.start_states
        #: How trials end (``paper`` or ``no-progress``; ``None`` for the hidden-state tasks).
        self.trial_rule: Optional[str] = core.trial_rule
        #: The time budget in control steps of 100 ms, where there is one.
        self.max_time_steps: Optional[int] = core.max_time_steps
        self._decisions = 0

    def _info(self, obs: np.ndarray, success: bool) -> dict[str, Any]:
        seen = obs.any()
        sensation = self.observation_names[int(obs.argmax())] if seen else None
        info: dict[str, Any] = {
            "decisions": self._decisions,
            "sensation": sensation,
            "is_success": success,
        }
        ending = self._core.ending
        if ending is not None:
            info["ending"] = ending
        return info

    def _start(self, options: Optional[dict[str, Any]]) -> int:
        if options is None:
            options = {}
        if not isinstance(options, dict):
            raise ArgumentError(f"options must be a dict, not {type(options).__name__}")
        unknown = sorted(str(k) for k in options if k != "start")
        if unknown:
            raise ArgumentError(f"unknown reset options {unknown} (only 'start')")
        if "start" in options:
            start = _integer(options["start"], "options['start']")
            if not 0 <= start < self.start_states:
                raise EnvError(
                    f"start state {start} does not exist: this environment has "
                    f"{self.start_states} (0 to {self.start_states - 1})"
                )
            return start
        if self._random_start:
            return int(self.np_random.integers(self.start_states))
        return 0

    def reset(
        self, *, seed: Optional[int] = None, options: Optional[dict[str, Any]] = None
    ) -> tuple[np.ndarray, dict[str, Any]]:
        if seed is not None:
            seed = _integer(seed, "seed")
            if seed < 0:
                raise EnvError(f"a seed is a non-negative integer, got {seed}")
        super().reset(seed=seed)
        start = self._start(options)
        # The Rust episode's seed comes from the seeded generator, so that `reset()` after
        # `reset(seed=s)` goes on deterministically.
        episode_seed = int(self.np_random.integers(0, 2**63))
        obs = self._core.reset(episode_seed, start)
        self._decisions = 0
        return obs.astype(np.float32), self._info(obs, False)

    def step(self, action: Any) -> tuple[np.ndarray, float, bool, bool, dict[str, Any]]:
        obs, reward, terminated, truncated = self._core.step(action)
        self._decisions += 1
        success = bool(terminated and reward > 0)
        info = self._info(obs, success)
        return obs.astype(np.float32), float(reward), terminated, truncated, info


class PathTask(_TthEnv):
    """The path task (``tth.gym.PathTask-v0``): the maze's grid under the paper's trial rule,
    the decision-level task under ``no-progress``."""

    def __init__(
        self,
        task: Optional[PathArg] = None,
        task_text: Optional[str] = None,
        trial_rule: Optional[str] = None,
    ):
        name, data = _source(task, task_text, "task")
        super().__init__(_Core.path_task(name, data, _rule(trial_rule)))
        self.task_name: str = self._core.name

    def demonstration(self) -> tuple[np.ndarray, np.ndarray]:
        """The teacher's path: one-hot sensations and one-hot right actions (steps by 4 each)."""
        return self._core.demonstration()


class KheperaMaze(_TthEnv):
    """The simulated Khepera robot in a maze (``tth.gym.KheperaMaze-v0``)."""

    def __init__(
        self,
        maze: Optional[PathArg] = None,
        maze_text: Optional[str] = None,
        noise: bool = True,
        senses: Optional[PathArg] = None,
        max_decisions: Optional[int] = None,
        trial_rule: Optional[str] = None,
    ):
        name, data = _source(maze, maze_text, "maze")
        senses_name, senses_data = _source(senses, None, "senses")
        core = _Core.khepera(
            name,
            data,
            _flag(noise, "noise"),
            senses_name,
            senses_data,
            _optional_count(max_decisions, "max_decisions"),
            _rule(trial_rule),
        )
        super().__init__(core)
        self.maze_name: str = self._core.name


class CheeseMaze(_TthEnv):
    """McCallum's cheese maze (``tth.gym.CheeseMaze-v0``)."""

    def __init__(self, max_steps: Optional[int] = None):
        core = _Core.cheese(_optional_count(max_steps, "max_steps"))
        super().__init__(core, random_start=True)


class TMaze(_TthEnv):
    """Bakker's T-maze with a corridor of ``length`` (``tth.gym.TMaze-v0``)."""

    def __init__(self, length: int = 10, max_steps: Optional[int] = None):
        core = _Core.tmaze(_integer(length, "length"), _optional_count(max_steps, "max_steps"))
        super().__init__(core, random_start=True)
        self.length: int = int(length)


class Tiger(_TthEnv):
    """The Tiger problem (``tth.gym.Tiger-v0``)."""

    def __init__(self, max_steps: Optional[int] = None):
        core = _Core.tiger(_optional_count(max_steps, "max_steps"))
        super().__init__(core, random_start=True)


def _limited(cls: type[_TthEnv]) -> Callable[..., gymnasium.Env]:
    """The entry point of ``cls``: the environment under a ``TimeLimit`` of its own core's
    truncation, so that ``env.spec.max_episode_steps`` is what the task does, whatever the
    keywords (``length=N`` of the T-maze, ``max_decisions``, ``max_steps``) make it."""

    def make(**kwargs: Any) -> gymnasium.Env:
        env = cls(**kwargs)
        steps = env._core.max_episode_steps
        return gymnasium.wrappers.TimeLimit(
            env, max_episode_steps=PATH_TASK_STEPS if steps is None else steps
        )

    make.__name__ = make.__qualname__ = f"make_{cls.__name__}"
    make.__doc__ = f"A {cls.__name__} under its TimeLimit."
    return make


#: The registered environments: their ids and classes (the keywords each takes are its
#: class's; the registry's kwargs are the defaults).
ENVIRONMENTS: dict[str, type[_TthEnv]] = {
    "tth.gym.PathTask-v0": PathTask,
    "tth.gym.KheperaMaze-v0": KheperaMaze,
    "tth.gym.CheeseMaze-v0": CheeseMaze,
    "tth.gym.TMaze-v0": TMaze,
    "tth.gym.Tiger-v0": Tiger,
}


def _register() -> None:
    for env_id, cls in ENVIRONMENTS.items():
        if env_id not in gymnasium.registry:
            gymnasium.register(id=env_id, entry_point=_limited(cls))


_register()
