"""Temporal transition hierarchies (Ring) and continual robot learning (Grossmann and Poli).

The engine (:class:`Tth`), its supervised trainer (:class:`SupervisedTrainer`), the learners
(:class:`QLearner`, :class:`ContinualLearner`) and, with Gymnasium installed, the registered
environments ``tth.gym.KheperaMaze-v0`` and ``tth.gym.PathTask-v0`` (see :mod:`tth.gym`).
``sequence_data`` hands out the strings of ``tth sequences`` for a seed, for learners written
in Python. Everything is computed by the Rust crates; errors carry their messages.
"""

from importlib.util import find_spec as _find_spec

from ._tth import (
    VERSION as __version__,
    CheckpointError,
    ConfigError,
    ContinualLearner,
    DivergenceError,
    EnvError,
    InputError,
    QLearner,
    SupervisedTrainer,
    Tth,
    TthError,
    sequence_data,
)

__all__ = [
    "CheckpointError",
    "ConfigError",
    "ContinualLearner",
    "DivergenceError",
    "EnvError",
    "InputError",
    "QLearner",
    "SupervisedTrainer",
    "Tth",
    "TthError",
    "sequence_data",
]

# With Gymnasium installed, `import tth` is enough for `gymnasium.make("tth.gym.PathTask-v0")`.
if _find_spec("gymnasium") is not None:
    from . import gym  # noqa: F401  (registers the environments)
