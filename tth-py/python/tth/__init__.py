"""Temporal transition hierarchies (Ring) and continual robot learning (Grossmann and Poli).

The engine (:class:`Tth`), its supervised trainer (:class:`SupervisedTrainer`), the learners
(:class:`QLearner`, :class:`ContinualLearner`) and, with Gymnasium installed, the registered
environments ``tth.gym.PathTask-v0``, ``tth.gym.KheperaMaze-v0``, ``tth.gym.CheeseMaze-v0``,
``tth.gym.TMaze-v0`` and ``tth.gym.Tiger-v0`` (see :mod:`tth.gym`). Everything is computed by
the Rust crates; errors carry their messages, and every error the package raises is a
:class:`TthError` (:class:`ArgumentError`, for an argument of the wrong type, is a
``TypeError`` too).
``sequence_data`` hands out the strings of ``tth sequences`` for a seed, for learners written
in Python.
"""

from importlib.util import find_spec as _find_spec

from ._tth import (
    VERSION as __version__,
    ArgumentError,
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
    read_input,
    sequence_data,
)

__all__ = [
    "ArgumentError",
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
    "read_input",
    "sequence_data",
]

# With Gymnasium installed, `import tth` is enough for `gymnasium.make("tth.gym.PathTask-v0")`.
if _find_spec("gymnasium") is not None:
    from . import gym  # noqa: F401  (registers the environments)
