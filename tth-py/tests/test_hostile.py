"""Hostile calls through Python: each refused with an exception of the package's own classes
(never PanicException, AttributeError or MemoryError), nothing read past the limits, nothing
blocked on a pipe."""

import os

import gymnasium
import numpy as np
import pytest

import tth

FIG1_ACTIONS = [0, 2, 2, 2, 1, 1, 3]


@pytest.fixture()
def core():
    env = tth._tth.Env.path_task()
    env.reset(0, 0)
    return env


@pytest.mark.parametrize("action", [1.7, 1.0, "1", True, False, np.True_, None, [1], np.float64(1)])
def test_an_action_must_be_an_integer(core, action):
    with pytest.raises(tth.ArgumentError, match="an action is an integer"):
        core.step(action)
    env = gymnasium.make("tth.gym.PathTask-v0")
    env.reset(seed=0)
    with pytest.raises(tth.ArgumentError):
        env.step(action)


def test_integers_of_numpy_and_python_are_actions_and_negatives_are_refused(core):
    assert core.step(np.int64(0))[2] is False
    assert core.step(2)[2] is False
    with pytest.raises(tth.EnvError, match="outside the action space"):
        core.step(-1)
    with pytest.raises(tth.EnvError, match="outside the action space"):
        core.step(4)


def test_argument_error_is_a_type_error_and_a_tth_error():
    assert issubclass(tth.ArgumentError, TypeError)
    assert issubclass(tth.ArgumentError, tth.TthError)
    assert tth.ArgumentError.__module__ == "tth"


@pytest.mark.parametrize("kwargs", [{"maze_text": 5}, {"maze": 5}, {"maze_text": b"---"},
                                    {"noise": "yes"}, {"max_decisions": 2.5},
                                    {"max_decisions": True}, {"senses": 3.0}])
def test_wrongly_typed_robot_options_are_argument_errors(kwargs):
    with pytest.raises(tth.ArgumentError):
        gymnasium.make("tth.gym.KheperaMaze-v0", **kwargs)


@pytest.mark.parametrize("kwargs", [{"task_text": 5}, {"task": ["x"]}, {"task": "a", "task_text": "b"}])
def test_wrongly_typed_task_options_are_argument_errors(kwargs):
    with pytest.raises(tth.ArgumentError):
        gymnasium.make("tth.gym.PathTask-v0", **kwargs)


def test_learning_before_any_step_is_refused():
    net = tth.Tth()
    with pytest.raises(tth.InputError, match="call step first"):
        net.learn_targets([0.0, 1.0, 0.0, 0.0])
    with pytest.raises(tth.InputError, match="call step first"):
        net.learn_errors([0.0] * 4)
    net.step([1.0, 0.0, 0.0, 0.0])
    assert net.learn_targets([0.0, 1.0, 0.0, 0.0]) == 0
    with pytest.raises(tth.InputError, match="the step 1 back"):
        net.learn_errors([0.0] * 4, lag=1)
    net.reset()
    with pytest.raises(tth.InputError, match="call step first"):
        net.learn_targets([0.0, 1.0, 0.0, 0.0])


def test_a_failed_step_is_no_step():
    net = tth.Tth()
    with pytest.raises(tth.InputError):
        net.step([np.nan, 0.0, 0.0, 0.0])
    with pytest.raises(tth.InputError, match="call step first"):
        net.learn_targets([0.0] * 4)


def test_the_unit_cap_defaults_to_the_command_lines_1000():
    assert tth.Tth().config["growth"]["max_units"] == 1000
    assert tth.Tth(growth={"max_units": 7}).config["growth"]["max_units"] == 7
    assert tth.Tth(growth={"max_units": 5000}).config["growth"]["max_units"] == 1000
    net = tth.Tth()
    net.set_growth({"max_units": None})
    assert net.config["growth"]["max_units"] == 1000
    loaded = tth.Tth.from_bytes(tth.Tth().to_bytes())
    assert loaded.config["growth"]["max_units"] == 1000


def test_random_data_stops_growing_at_the_cap():
    """Random targets make the network grow without end; the default cap stops it at 1,000
    high-level units and counts what it refused."""
    rng = np.random.default_rng(1)
    net = tth.Tth(inputs=4, outputs=4, growth={"max_units": 30})
    for _ in range(3000):
        net.step(rng.random(4))
        net.learn_targets(rng.random(4))
    assert net.high_level_units == 30 and net.refused_growth > 0


@pytest.mark.parametrize("widths", [(1048576, 1048576), (1025, 4), (4, 1025), (2**40, 1)])
def test_network_widths_over_the_limit_are_refused_before_any_allocation(widths):
    inputs, outputs = widths
    with pytest.raises(tth.ConfigError, match="over the limit of 1024"):
        tth.Tth(inputs=inputs, outputs=outputs)


def test_the_widest_network_allowed_is_built():
    assert tth.Tth(inputs=1024, outputs=1024).inputs == 1024


@pytest.mark.parametrize("path", ["/dev/zero", "/dev/null", "/"])
def test_only_regular_files_are_read(path):
    if not os.path.exists(path):
        pytest.skip(f"{path} does not exist here")
    with pytest.raises(tth.InputError, match="not a regular file|a directory"):
        tth.Tth.load(path)
    with pytest.raises(tth.InputError):
        gymnasium.make("tth.gym.PathTask-v0", task=path)
    with pytest.raises(tth.InputError):
        gymnasium.make("tth.gym.KheperaMaze-v0", senses=path)
    with pytest.raises(tth.InputError):
        gymnasium.make("tth.gym.KheperaMaze-v0", maze=path)


def test_a_fifo_is_refused_without_blocking(tmp_path):
    fifo = tmp_path / "maze.fifo"
    os.mkfifo(fifo)
    for call in (
        lambda: tth.Tth.load(fifo),
        lambda: gymnasium.make("tth.gym.KheperaMaze-v0", maze=fifo),
        lambda: gymnasium.make("tth.gym.PathTask-v0", task=fifo),
        lambda: tth.read_input(fifo),
    ):
        with pytest.raises(tth.InputError, match="not a regular file"):
            call()


def test_files_over_64_mib_are_refused_before_reading(tmp_path):
    big = tmp_path / "big.json"
    with open(big, "wb") as f:
        f.truncate((64 << 20) + 1)  # sparse: no disk, no memory
    with pytest.raises(tth.InputError, match="over the limit of 67108864"):
        tth.Tth.load(big)
    with pytest.raises(tth.InputError, match="over the limit"):
        gymnasium.make("tth.gym.KheperaMaze-v0", senses=big)
    with pytest.raises(tth.InputError, match="over the limit"):
        gymnasium.make("tth.gym.PathTask-v0", task=big)


def test_missing_and_damaged_files(tmp_path):
    with pytest.raises(tth.InputError, match="cannot read"):
        tth.Tth.load(tmp_path / "none.tth")
    junk = tmp_path / "junk.tth"
    junk.write_bytes(b"\0" * 100)
    with pytest.raises(tth.CheckpointError, match="junk.tth"):
        tth.Tth.load(junk)
    with pytest.raises(tth.ArgumentError):
        tth.Tth.load(5)


def test_a_saved_network_reads_back(tmp_path):
    net = tth.Tth()
    net.step([1.0, 0.0, 0.0, 0.0])
    net.learn_targets([0.0, 1.0, 0.0, 0.0])
    path = tmp_path / "net.tth"
    net.save(path)
    back = tth.Tth.load(path)
    np.testing.assert_array_equal(back.weights, net.weights)


@pytest.mark.parametrize("x", ["abc", {"a": 1}, object()])
def test_a_step_input_of_the_wrong_type_is_an_argument_error(x):
    with pytest.raises(tth.ArgumentError, match="input"):
        tth.Tth().step(x)


@pytest.mark.parametrize(
    "exploration",
    [
        {"epsilon_greedy": {"epsilon": float("nan")}},
        {"epsilon_greedy": {"epsilon": 1.5}},
        {"utility_proportional": {"min_probability": float("inf")}},
    ],
)
def test_an_exploration_setting_out_of_range_is_refused_by_the_librarys_check(exploration):
    # The same check plans and `tth paper` make: a NaN epsilon was taken before.
    net = tth.Tth(inputs=4, outputs=4)
    with pytest.raises(tth.TthError):
        tth.QLearner(net, exploration=exploration)
