"""A Hypothesis campaign over the Python API and the Gymnasium environments: arbitrary calls
either succeed or raise an exception of the package's own classes (``tth.TthError`` and its
subclasses). Anything else fails the test: a ``PanicException`` (it derives from
``BaseException``, so it is never caught here), an ``AttributeError``, a ``MemoryError``, a
plain ``TypeError`` of the package's own code.

The one other exception let through is PyO3's refusal of an argument of the wrong type for a
typed parameter (``lag=-1`` for an unsigned count, ``seed="x"``): a ``TypeError`` or
``OverflowError`` that names the parameter (a note ``while processing 'lag'``), raised before
any of the package's code runs. It is counted apart.

Small in CI (``TTH_CAMPAIGN_EXAMPLES``, 150 inputs per surface by default); the documented
campaign is ``TTH_CAMPAIGN_EXAMPLES=100000 TTH_CAMPAIGN_REPORT=campaign.json python -m pytest
-q -p no:cacheprovider tests/test_campaign.py`` (see ``docs/python.md``), which writes the
figures: inputs, outcomes, the slowest input and the peak resident memory.
"""

from __future__ import annotations

import atexit
import json
import os
import resource
import time
from collections import Counter
from typing import Any, Callable

import gymnasium
import numpy as np
from hypothesis import HealthCheck, given, settings
from hypothesis import strategies as st

import tth

EXAMPLES = int(os.environ.get("TTH_CAMPAIGN_EXAMPLES", "150"))
REPORT = os.environ.get("TTH_CAMPAIGN_REPORT")
CAMPAIGN = settings(
    max_examples=EXAMPLES,
    deadline=None,
    derandomize=True,  # the same inputs on every run: CI cannot flake
    database=None,
    suppress_health_check=list(HealthCheck),
)

#: Per surface: inputs tried, outcomes, and the slowest input (seconds, its repr).
STATS: dict[str, dict[str, Any]] = {}


def _write_report() -> None:
    if not REPORT:
        return
    peak_kib = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    with open(REPORT, "w") as f:
        json.dump({"examples_per_surface": EXAMPLES, "peak_rss_kib": peak_kib,
                   "surfaces": STATS}, f, indent=1, sort_keys=True)


atexit.register(_write_report)


def _pyo3_argument_error(e: BaseException) -> bool:
    """PyO3's refusal of a typed parameter: it names the parameter in a note (PyO3 0.30:
    ``while processing 'lag'``) or in the message (``argument 'lag': ...``)."""
    notes = getattr(e, "__notes__", [])
    return str(e).startswith("argument '") or any(
        n.startswith("while processing '") for n in notes
    )


def attempt(surface: str, call: Callable[[], Any], shown: Any) -> None:
    """Runs `call`; an exception of the package's classes is a refusal, anything else fails."""
    stats = STATS.setdefault(
        surface, {"inputs": 0, "outcomes": Counter(), "slowest_s": 0.0, "slowest": ""}
    )
    start = time.perf_counter()
    try:
        call()
        outcome = "accepted"
    except tth.TthError as e:
        outcome = type(e).__name__
    except (TypeError, OverflowError) as e:
        if not _pyo3_argument_error(e):
            raise
        outcome = "pyo3-argument-" + type(e).__name__
    elapsed = time.perf_counter() - start
    stats["inputs"] += 1
    stats["outcomes"][outcome] += 1
    if elapsed > stats["slowest_s"]:
        stats["slowest_s"] = elapsed
        stats["slowest"] = repr(shown)[:200]


# Values of every kind a caller might pass where a number, a vector or a name is meant.
scalars = st.one_of(
    st.none(),
    st.booleans(),
    st.integers(min_value=-(2**70), max_value=2**70),
    st.floats(allow_nan=True, allow_infinity=True),
    st.text(max_size=8),
    st.binary(max_size=8),
)
values = st.recursive(
    scalars,
    lambda inner: st.one_of(
        st.lists(inner, max_size=6),
        st.dictionaries(st.text(max_size=8), inner, max_size=4),
    ),
    max_leaves=12,
)
vectors = st.one_of(
    st.lists(st.floats(allow_nan=True, allow_infinity=True), max_size=6),
    st.lists(st.floats(-2, 2), min_size=4, max_size=4),
    values,
)
CONFIG_KEYS = ["inputs", "outputs", "learning_rate", "growth", "bias", "max_lag",
               "weight_init", "seed", "activation", "nonsense"]
GROWTH_KEYS = ["max_units", "rule", "max_height", "min_learn_steps", "nonsense"]
config_fields = st.dictionaries(
    st.sampled_from(CONFIG_KEYS),
    st.one_of(values, st.integers(0, 2**64), st.dictionaries(st.sampled_from(GROWTH_KEYS),
                                                               values, max_size=3)),
    max_size=4,
)


@CAMPAIGN
@given(fields=config_fields)
def test_network_construction(fields):
    attempt("Tth(**fields)", lambda: tth.Tth(**fields), fields)


@CAMPAIGN
@given(calls=st.lists(st.tuples(st.sampled_from(["step", "targets", "errors", "reset",
                                                 "rate", "growth"]), vectors,
                                st.integers(-3, 6)), max_size=12))
def test_network_calls(calls):
    net = tth.Tth(inputs=4, outputs=4, growth={"max_units": 20})

    def run(kind, value, lag):
        if kind == "step":
            net.step(value)
        elif kind == "targets":
            net.learn_targets(value)
        elif kind == "errors":
            net.learn_errors(value, lag=lag)
        elif kind == "reset":
            net.reset()
        elif kind == "rate":
            net.set_learning_rate(value)
        else:
            net.set_growth(value)

    for kind, value, lag in calls:
        attempt(f"Tth.{kind}", lambda: run(kind, value, lag), (kind, value, lag))


@CAMPAIGN
@given(data=st.one_of(st.binary(max_size=300), st.just(b"")))
def test_network_bytes(data):
    good = tth.Tth().to_bytes()
    attempt("Tth.from_bytes", lambda: tth.Tth.from_bytes(data), data)
    # The real frame, one byte changed or cut short.
    if data:
        i = data[0] % len(good)
        flipped = good[:i] + bytes([good[i] ^ (data[-1] | 1)]) + good[i + 1:]
        attempt("Tth.from_bytes(damaged)", lambda: tth.Tth.from_bytes(flipped), (i, data[-1]))
        attempt("Tth.from_bytes(cut)", lambda: tth.Tth.from_bytes(good[:i]), i)


ENV_KWARGS = {
    "tth.gym.PathTask-v0": ["task", "task_text"],
    "tth.gym.KheperaMaze-v0": ["maze", "maze_text", "noise", "senses", "max_decisions"],
    "tth.gym.CheeseMaze-v0": ["max_steps"],
    "tth.gym.TMaze-v0": ["length", "max_steps"],
    "tth.gym.Tiger-v0": ["max_steps"],
}
TEXTS = st.one_of(
    st.text(max_size=60),
    st.sampled_from(["---\n#####\n#S.G#\n#####\n", "name = x\n---\n#S#\n#G#\n", "{}", "[]",
                     '{"name": "t", "events": []}', "---\n", "cell_mm = -1\n---\n#SG#\n"]),
)


@st.composite
def env_options(draw):
    env_id = draw(st.sampled_from(sorted(ENV_KWARGS)))
    keys = draw(st.lists(st.sampled_from(ENV_KWARGS[env_id]), unique=True, max_size=2))
    kwargs = {}
    for key in keys:
        if key.endswith("_text"):
            kwargs[key] = draw(st.one_of(TEXTS, values))
        elif key in ("task", "maze", "senses"):
            kwargs[key] = draw(st.one_of(
                st.sampled_from(["/dev/null", "/", "/nonexistent/x", "", "."]), values))
        else:
            kwargs[key] = draw(st.one_of(st.integers(-2, 1200), values))
    return env_id, kwargs


@settings(CAMPAIGN, max_examples=max(1, EXAMPLES // 3))
@given(case=env_options())
def test_environment_construction(case):
    env_id, kwargs = case
    attempt(f"make({env_id})", lambda: gymnasium.make(env_id, **kwargs), kwargs)


actions = st.one_of(st.integers(-2, 6), st.floats(), st.booleans(), st.text(max_size=3),
                    st.none(), st.just(np.int64(1)), st.just(np.float32(1.0)))
resets = st.tuples(
    st.one_of(st.none(), st.integers(-5, 2**70), st.floats(), st.text(max_size=3)),
    st.one_of(st.none(), st.dictionaries(st.sampled_from(["start", "x"]),
                                         st.one_of(st.integers(-2, 12), values), max_size=2),
              values),
)
ENVS = {env_id: gymnasium.make(env_id).unwrapped for env_id in ENV_KWARGS}


@CAMPAIGN
@given(env_id=st.sampled_from(sorted(ENV_KWARGS)),
       calls=st.lists(st.one_of(st.tuples(st.just("reset"), resets),
                                st.tuples(st.just("step"), actions)), max_size=25))
def test_environment_episodes(env_id, calls):
    env = ENVS[env_id]

    def run(kind, arg):
        if kind == "reset":
            seed, options = arg
            obs, info = env.reset(seed=seed, options=options)
        else:
            obs, reward, terminated, truncated, info = env.step(arg)
            assert np.isfinite(reward)
        assert env.observation_space.contains(obs), obs
        assert isinstance(info["is_success"], bool)

    for kind, arg in calls:
        attempt(f"{env_id}.{kind}", lambda: run(kind, arg), (kind, arg))


@settings(CAMPAIGN, max_examples=max(1, EXAMPLES // 10))
@given(seed=st.integers(0, 2**64 - 1), trials=st.integers(1, 3),
       exploration=st.one_of(st.none(), values,
                             st.just({"epsilon_greedy": {"epsilon": float("nan")}}),
                             st.just({"boltzmann": {"temperature": -1.0}})),
       gamma=st.one_of(st.floats(), st.none()))
def test_learners(seed, trials, exploration, gamma):
    env = ENVS["tth.gym.PathTask-v0"]
    config = {} if gamma is None else {"gamma": gamma}

    def run():
        learner = tth.QLearner(tth.Tth(), seed=seed, exploration=exploration, **config)
        for k in range(trials):
            learner.trial(env, number=k + 1, seed=seed)

    attempt("QLearner", run, (seed, exploration, gamma))
